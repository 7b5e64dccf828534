// sonoservo campaign FILE: many runs of a scenario from seeded random starts (components/campaign).
#include <sonoservo/campaign/campaign_run.hpp>

#include <csignal>
#include <cstdio>
#include <iostream>
#include <thread>

#include "commands.hpp"

namespace sonoservo::cli {
namespace {

std::atomic<bool> interrupted{false};

void bar(int done, int total) {
  const int width = 40, filled = total > 0 ? done * width / total : 0;
  std::fprintf(stderr, "\rcampaign [%s%s] %d/%d runs", std::string(filled, '#').c_str(),
               std::string(width - filled, ' ').c_str(), done, total);
  if (done == total) std::fprintf(stderr, "\n");
}

}  // namespace

void addCampaignCommand(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto options = std::make_shared<campaign::CampaignOptions>();
  options->out = "campaign_out";
  options->jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  auto out = std::make_shared<std::string>("campaign_out");
  auto noPlots = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("campaign",
                                 "Run a scenario many times from seeded random starts (no DDS). Writes DIR/runs.csv\n"
                                 "(one row per run, appended as runs finish), DIR/summary.json (success rate with\n"
                                 "its 95 % interval) and DIR/success_vs_offset.png. Exit status 0 when every run is\n"
                                 "done, 1 when interrupted (run again with --resume), 2 for a bad file.");
  cmd->add_option("file", *file, "campaign YAML file (docs/formats.md#campaign-files)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", *out, "output directory (created)");
  cmd->add_option("--jobs", options->jobs, "runs in parallel (default: the number of cores)");
  cmd->add_flag("--resume", options->resume, "keep the runs DIR/runs.csv already holds, run only the missing ones");
  cmd->add_flag("--no-plots", *noPlots, "skip success_vs_offset.png");
  cmd->callback([=] {
    const campaign::CampaignSpec spec = campaign::loadCampaignFile(*file);
    campaign::CampaignOptions o = *options;
    o.out = *out;
    o.plots = !*noPlots;
    std::signal(SIGINT, [](int) { interrupted = true; });
    std::signal(SIGTERM, [](int) { interrupted = true; });
    const auto runs = campaign::runCampaign(spec, o, bar, interrupted);
    const auto s = campaign::summarize(runs);
    std::fprintf(stderr, "\n");
    std::printf(
        "campaign: %d of %d runs, %d successes (%.1f %%, 95 %% interval %.1f-%.1f %%), %d converged in "
        "features\nresults: %s\n",
        s.runs, spec.runs, s.successes, 100 * s.rate, 100 * s.low, 100 * s.high, s.converged,
        (std::filesystem::path(*out) / "summary.json").c_str());
    if (s.runs < spec.runs) throw CLI::RuntimeError(1);
  });
}

}  // namespace sonoservo::cli
