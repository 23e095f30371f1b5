#include <iostream>
#include <memory>

#include "harness/cli/Commands.h"
#include "harness/cli/ReportWriter.h"

namespace rgbdbench::cli {

namespace {

struct ReportOptions {
    std::filesystem::path run;
    std::filesystem::path out;
    std::vector<std::string> profiles;
    std::vector<std::string> published;
};

}  // namespace

Action AddReportCommand(CLI::App& app) {
    auto o = std::make_shared<ReportOptions>();
    app.add_option("run", o->run, "Run folder written by `rgbdbench run`")->required();
    app.add_option("--out", o->out, "Report folder (default: <run>/report)");
    app.add_option("--profile", o->profiles, "Metric profile(s) (default: the run's own)");
    app.add_option("--published", o->published,
                   "Published numbers to show beside ours, FILE#TABLE (e.g. "
                   "configs/published/otr_cvpr2019.json#ptb_table1); repeatable (default: the "
                   "run config's \"published\" tables)");
    return [o] {
        const auto out = o->out.empty() ? o->run / "report" : o->out;
        WriteRunReport(o->run, out, o->profiles, o->published, false, std::cerr);
        return 0;
    };
}

}  // namespace rgbdbench::cli
