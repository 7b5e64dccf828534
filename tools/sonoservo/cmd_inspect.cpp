// sonoservo inspect: the section a probe pose sees in a phantom, with its moments, features and
// interaction rows (exact model normals).
#include <iostream>

#include "commands.hpp"
#include "section_json.hpp"
#include "sonoservo/phantom/slicer.hpp"

namespace sonoservo::cli {

void addInspectCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("inspect",
                                 "Slice a phantom at a probe pose and print the section as JSON: contour, normals,\n"
                                 "moments m_ij (i+j<=3), the eight features and their interaction rows\n"
                                 "(columns vx,vy,vz,wx,wy,wz). Extra sections (if the plane cuts several)\n"
                                 "are listed under \"sections\", largest first.");
  auto phantom_file = std::make_shared<std::string>();
  auto pose_text = std::make_shared<std::string>();
  auto points = std::make_shared<int>(400);
  cmd->add_option("--phantom", *phantom_file, "phantom YAML file (shapes: ...)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--pose", *pose_text, "probe pose x,y,z,tux,tuy,tuz (m, rad; rotation vector)")->required();
  cmd->add_option("--points", *points, "contour points per section")->check(CLI::Range(8, 1000000));
  cmd->callback([=] {
    const phantom::Phantom ph = phantom::loadPhantomFile(*phantom_file);
    const Pose pose = parsePose(*pose_text);
    phantom::SliceOptions options;
    options.points = *points;
    const auto sections = phantom::slice(ph, pose, options);
    nlohmann::json all = nlohmann::json::array();
    for (const auto& c : sections) {
      nlohmann::json j = sectionJson(computeSectionFeatures(c));
      j["contour"] = pointsJson(c.points);
      j["normals"] = normalsJson(c.normals);
      all.push_back(std::move(j));
    }
    nlohmann::json out = all.front();
    out["sections"] = all;
    out["pose"] = {pose.toVector()[0], pose.toVector()[1], pose.toVector()[2],
                   pose.toVector()[3], pose.toVector()[4], pose.toVector()[5]};
    std::cout << out.dump(2) << "\n";
  });
}

}  // namespace sonoservo::cli
