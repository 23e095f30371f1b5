// `rgbdbench trax-server --plugin NAME --type TYPE [--parameters JSON] [--intrinsics fx,fy,cx,cy]
// [--channels color,depth]`: serves one tracker plugin over TraX on standard input and output
// (harness/trax/TraxServer.h), so that the VOT toolkit or any TraX client runs it. Standard
// output carries the protocol only: whatever the plugin prints there goes to standard error.
#include <unistd.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "harness/cli/Commands.h"
#include "harness/cli/TraxServer.h"
#include "harness/common/Error.h"
#include "harness/plugin/PluginRegistry.h"
#include "harness/plugin/TrackerInstance.h"

namespace rgbdbench::cli {

namespace {

struct TraxServerCliOptions {
    std::string plugin, type, parameters = "{}", intrinsics, channels = "color,depth";
};

harness::Intrinsics ParseIntrinsics(const std::string& text) {
    std::vector<double> values;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t comma = std::min(text.find(',', start), text.size());
        const std::string item = text.substr(start, comma - start);
        try {
            size_t used = 0;
            values.push_back(std::stod(item, &used));
            if (used != item.size()) throw std::invalid_argument(item);
        } catch (const std::exception&) {
            throw harness::Error("--intrinsics: '" + item +
                                 "' is not a number (give fx,fy,cx,cy in pixels)");
        }
        start = comma + 1;
    }
    if (values.size() != 4)
        throw harness::Error("--intrinsics: expected 4 numbers fx,fy,cx,cy, got " +
                             std::to_string(values.size()));
    if (!(values[0] > 0) || !(values[1] > 0))
        throw harness::Error("--intrinsics: the focal lengths fx and fy must be positive");
    return {values[0], values[1], values[2], values[3]};
}

}  // namespace

Action AddTraxServerCommand(CLI::App& app, const PluginOptions& plugins) {
    auto o = std::make_shared<TraxServerCliOptions>();
    app.add_option("--plugin", o->plugin,
                   "Plugin name (as `rgbdbench plugins` lists it) or library path")
        ->required();
    app.add_option("--type", o->type, "Tracker type of the plugin")->required();
    app.add_option("--parameters", o->parameters,
                   "The tracker's parameters as a JSON object (defaults for omitted keys)");
    app.add_option(
        "--intrinsics", o->intrinsics,
        "Camera intrinsics fx,fy,cx,cy in pixels (default: Kinect's, scaled to the image width)");
    app.add_option("--channels", o->channels,
                   "Channels the hello asks for: color,depth (default) or color");
    return [o, &plugins] {
        const nlohmann::json parameters = nlohmann::json::parse(o->parameters, nullptr, false);
        if (parameters.is_discarded() || !parameters.is_object())
            throw harness::Error("--parameters: not a JSON object: " + o->parameters);
        const harness::PluginRegistry registry(PluginFolders(plugins));
        harness::TraxServerOptions options;
        options.plugin = registry.Find(o->plugin);
        options.tracker_type = options.plugin->FindTrackerType(o->type).name;
        options.parameters_json = parameters.dump();
        // Refused parameters are the command line's mistake: say so now, not at the first frame.
        harness::TrackerInstance(options.plugin, options.tracker_type, options.parameters_json);
        if (!o->intrinsics.empty()) options.intrinsics = ParseIntrinsics(o->intrinsics);
        try {
            options.channels = trax::ParseTraxChannels(o->channels);
        } catch (const std::exception& e) {
            throw harness::Error(std::string("--channels: ") + e.what());
        }
        if (options.channels.empty() || options.channels.front() != trax::TraxChannel::kColor ||
            options.channels.size() > 2 ||
            (options.channels.size() == 2 && options.channels[1] != trax::TraxChannel::kDepth))
            throw harness::Error("--channels: give color,depth or color");
        // The protocol gets its own copy of standard output; descriptor 1 becomes standard
        // error, so a plugin's own printing cannot break into a message.
        options.output_fd = dup(STDOUT_FILENO);
        if (options.output_fd < 0 || dup2(STDERR_FILENO, STDOUT_FILENO) < 0)
            throw harness::Error("cannot set up standard output for the protocol");
        std::cout.flush();
        return harness::ServeTraxSession(options, std::cerr);
    };
}

}  // namespace rgbdbench::cli
