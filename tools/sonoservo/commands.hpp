#pragma once
// Subcommands of the sonoservo CLI: each adds itself to the app and runs when selected.
#include <CLI/CLI.hpp>

namespace sonoservo::cli {

void addInspectCommand(CLI::App& app);
void addFeaturesCommand(CLI::App& app);
void addSimCommand(CLI::App& app);
void addCampaignCommand(CLI::App& app);
// The DDS component graph (builds with DDS only): cmd_launch.cpp, cmd_container.cpp, cmd_topic.cpp.
void addLaunchCommand(CLI::App& app);
void addContainerCommand(CLI::App& app);
void addTopicCommand(CLI::App& app);
// Recordings (MCAP): cmd_record.cpp, cmd_play.cpp.
void addRecordCommand(CLI::App& app);
void addPlayCommand(CLI::App& app);
// Live views: cmd_bridge.cpp.
void addBridgeCommand(CLI::App& app);

/// Exit status for errors the user can fix (bad file, bad value); 1 is kept for failed runs.
inline constexpr int kUsageError = 2;

}  // namespace sonoservo::cli
