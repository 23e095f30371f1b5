# Sourced by scripts/setup.sh and scripts/sanitize.sh: sets ccache_launcher to the CMake
# arguments that compile through ccache when it is installed (empty otherwise), and makes its
# cache hits independent of where the clone lives, so that every clean clone on a machine (CI's
# included) shares one cache: paths are hashed relative to the clone (CCACHE_BASEDIR) and the
# working folder is not hashed (CCACHE_NOHASHDIR; debug info then names the first clone's
# folders, which only a debugger sees). RGBDBENCH_CCACHE=OFF turns it off.
ccache_launcher=()
if [ "${RGBDBENCH_CCACHE:-ON}" != OFF ] && command -v ccache > /dev/null; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
  export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
  ccache_launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
