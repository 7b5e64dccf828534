// sonoservo_volume: writes the synthetic stand-ins for the thesis's realistic phantoms
// (METHOD 10.2) and prints volume headers.
//   sonoservo_volume egg OUT.(mha|mhd|nrrd|nhdr) [--spacing m] [--seed n]
//   sonoservo_volume asymmetric OUT.(...) [--spacing m]
//   sonoservo_volume info FILE
#include <CLI/CLI.hpp>
#include <iostream>

#include "sonoservo/imaging/errors.hpp"
#include "sonoservo/imaging/volume_generators.hpp"
#include "sonoservo/imaging/volume_io.hpp"

using namespace sonoservo::imaging;

int main(int argc, char** argv) {
  CLI::App app{"Generate and inspect sonoservo volumes (files store mm, like ITK / 3D Slicer)"};
  app.require_subcommand(1);
  std::string output, input;
  double spacing = 0.2e-3;
  std::uint64_t seed = 1;
  bool gzip = false;
  auto* egg =
      app.add_subcommand("egg", "intensity volume: egg-shaped hypoechoic object in speckled tissue (thesis 5.3)");
  auto* asym = app.add_subcommand("asymmetric", "label volume (0/1): asymmetric union of ellipsoids (thesis 5.4)");
  auto* info = app.add_subcommand("info", "print a volume's size, spacing, pose and value range");
  for (auto* cmd : {egg, asym}) {
    cmd->add_option("output", output, "output file (.mha, .mhd, .nrrd, .nhdr)")->required();
    cmd->add_option("--spacing", spacing, "voxel size in m")->check(CLI::PositiveNumber);
    cmd->add_flag("--gzip", gzip, "gzip the data (NRRD only)");
  }
  egg->add_option("--seed", seed, "speckle seed");
  info->add_option("file", input, "volume file")->required()->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  try {
    VolumeBox box;
    box.spacing = spacing;
    VolumeFileOptions file_options;
    file_options.gzip = gzip;
    if (egg->parsed()) {
      BModeParameters bmode;
      bmode.seed = seed;
      saveVolume(makeEggVolume(EggShape{}, box, bmode), output, file_options);
      std::cout << "wrote " << output << '\n';
    } else if (asym->parsed()) {
      saveVolume(makeLabelVolume(*makeAsymmetricField(), box), output, file_options);
      std::cout << "wrote " << output << '\n';
    } else {
      const Volume v = loadVolume(input);
      float lo = v.data().front(), hi = lo;
      for (float x : v.data()) lo = std::min(lo, x), hi = std::max(hi, x);
      std::cout << "size " << v.size().transpose() << "\nspacing_m " << v.spacing().transpose() << "\npose "
                << v.worldTVolume().toVector().transpose() << "\ntype " << toString(v.storedType) << "\nrange " << lo
                << " .. " << hi << '\n';
    }
  } catch (const std::exception& e) {
    std::cerr << "sonoservo_volume: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
