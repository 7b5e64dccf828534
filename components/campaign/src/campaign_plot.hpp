#pragma once
// success_vs_offset.png: the share of successful runs per bin of the start's offset, against the
// position offset (mm) and against the rotation offset (deg), with each bin's Wilson 95 % interval.
#include <sonoservo/campaign/campaign_run.hpp>

#include <filesystem>
#include <vector>

namespace sonoservo::campaign {

void writeSuccessPlot(const std::vector<RunOutcome>& runs, const CampaignSpec& spec, const std::filesystem::path& file);

}  // namespace sonoservo::campaign
