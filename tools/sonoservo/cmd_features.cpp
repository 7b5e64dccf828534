// sonoservo features: moments and features of a contour given as CSV, and its interaction rows
// when the file carries normals.
#include <iostream>

#include "commands.hpp"
#include "contour_csv.hpp"
#include "section_json.hpp"

namespace sonoservo::cli {

void addFeaturesCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("features",
                                 "Print the moments and features of a contour (JSON), and the interaction rows\n"
                                 "when normals are given. CSV: one vertex per line, 'x,y' in metres (probe frame),\n"
                                 "optionally ',fx,fy,fz' (surface normal, probe frame). Either orientation.");
  auto file = std::make_shared<std::string>();
  cmd->add_option("--contour", *file, "contour CSV file")->required()->check(CLI::ExistingFile);
  cmd->callback([=] {
    const Contour c = readContourCsv(*file);
    std::cout << sectionJson(computeSectionFeatures(c)).dump(2) << "\n";
  });
}

}  // namespace sonoservo::cli
