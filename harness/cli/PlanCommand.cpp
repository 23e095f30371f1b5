#include <iostream>
#include <memory>

#include "harness/cli/Commands.h"
#include "harness/config/ExperimentConfig.h"
#include "harness/run/ExperimentPlan.h"

namespace rgbdbench::cli {

namespace {

struct PlanCommandOptions {
    std::filesystem::path config;
    std::vector<std::filesystem::path> datasets;
    std::filesystem::path out;
    std::string shard;
    bool json = false;
};

}  // namespace

Action AddPlanCommand(CLI::App& app, const PluginOptions& plugins) {
    auto o = std::make_shared<PlanCommandOptions>();
    app.add_option("config", o->config, "Experiment config (JSON)")->required();
    app.add_option("--dataset", o->datasets, "As for run: replace the config's datasets");
    app.add_option("--out", o->out, "As for run: the output folder whose stored results count");
    app.add_option("--shard", o->shard, "Only slice K/N of the job list");
    app.add_flag("--json", o->json, "Print the plan as JSON");
    return [o, &plugins] {
        const harness::ExperimentConfig config = harness::ReadExperimentConfig(o->config);
        const harness::PluginRegistry registry(PluginFolders(plugins));
        harness::PlanOptions options;
        options.dataset_overrides = o->datasets;
        if (!o->out.empty()) options.output = o->out;
        if (!o->shard.empty()) options.shard = harness::ParseShard(o->shard);
        const auto plan = harness::PlanExperiment(config, registry, options, std::cerr);
        if (o->json) std::cout << harness::PlanToJson(*plan).dump(2) << "\n";
        else harness::PrintPlan(*plan, std::cout);
        return 0;
    };
}

}  // namespace rgbdbench::cli
