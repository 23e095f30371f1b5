#!/usr/bin/env bash
# Installs a built rgbdbench tree into a temporary prefix, then configures and builds
# trackers/example on its own against that installation with find_package(rgbdbench), as a
# researcher would, and checks the result is a plugin: it exports rgbdbench_plugin_entry.
#
# usage: OutOfTreeExampleBuild.sh <cmake> <rgbdbench build dir> <example source dir>
set -euo pipefail

cmake=$1
build_dir=$2
example_dir=$3

work=$(mktemp -d "${TMPDIR:-/tmp}/rgbdbench-out-of-tree.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix

fail() { echo "FAIL: $*" >&2; exit 1; }

"$cmake" --install "$build_dir" --prefix "$prefix" > "$work/install.log" \
  || { cat "$work/install.log"; fail "cmake --install"; }

for f in include/rgbdbench/plugin_abi.h include/rgbdbench/plugin.hpp \
         lib/cmake/rgbdbench/rgbdbenchConfig.cmake \
         lib/cmake/rgbdbench/rgbdbenchConfigVersion.cmake \
         lib/cmake/rgbdbench/rgbdbenchTargets.cmake \
         lib/cmake/rgbdbench/RgbdbenchPlugin.cmake; do
  [[ -f $prefix/$f ]] || fail "$f was not installed"
done

# The plugins built in the tree, and the CLI when it was built, which must find them from the
# installed layout (bin/ and lib/rgbdbench/plugins/) without being told where they are.
for f in lib/rgbdbench/plugins/librgbdbench_opencv.so \
         lib/rgbdbench/plugins/librgbdbench_example.so; do
  [[ -f $prefix/$f ]] || fail "$f was not installed"
done
if [[ -x $build_dir/rgbdbench ]]; then
  [[ -x $prefix/bin/rgbdbench ]] || fail "bin/rgbdbench was not installed"
  listing=$(env -u RGBDBENCH_PLUGIN_PATH "$prefix/bin/rgbdbench" plugins) \
    || fail "installed rgbdbench plugins failed: $listing"
  for name in opencv example; do
    grep -qw "$name" <<< "$listing" \
      || fail "installed rgbdbench plugins does not list '$name': $listing"
  done
fi

# Only the installed package may be found: no path back into the source or build tree.
"$cmake" -S "$example_dir" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF > "$work/configure.log" 2>&1 \
  || { cat "$work/configure.log"; fail "configuring the example out of tree"; }
grep -q "rgbdbench_DIR:PATH=$prefix/lib/cmake/rgbdbench" "$work/build/CMakeCache.txt" \
  || fail "find_package(rgbdbench) did not find the installed package"
"$cmake" --build "$work/build" -j2 > "$work/build.log" 2>&1 \
  || { cat "$work/build.log"; fail "building the example out of tree"; }

plugin=$work/build/plugins/librgbdbench_example.so
[[ -f $plugin ]] || fail "no $plugin (rgbdbench_add_plugin's default output dir is <build>/plugins)"
nm -D --defined-only "$plugin" | grep -qE ' T rgbdbench_plugin_entry$' \
  || fail "$plugin does not export rgbdbench_plugin_entry"
# Hidden visibility: none of the plugin's own C++ symbols is exported.
if nm -D --defined-only -C "$plugin" | grep -E ' (T|W) ' | grep -q 'example::'; then
  fail "$plugin exports its internal symbols"
fi

# The configurable output directory.
"$cmake" -S "$example_dir" -B "$work/build2" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DRGBDBENCH_PLUGIN_OUTPUT_DIR="$work/elsewhere" > /dev/null 2>&1 \
  || fail "configuring with RGBDBENCH_PLUGIN_OUTPUT_DIR"
"$cmake" --build "$work/build2" -j2 > /dev/null 2>&1 \
  || fail "building with RGBDBENCH_PLUGIN_OUTPUT_DIR"
[[ -f $work/elsewhere/librgbdbench_example.so ]] || fail "RGBDBENCH_PLUGIN_OUTPUT_DIR was ignored"

echo "out-of-tree build of the example against $prefix: OK"
