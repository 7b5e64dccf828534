// sonoservo: command-line entry point. Subcommands live in cmd_*.cpp.
#include <iostream>

#include "commands.hpp"

#ifdef HAVE_SONOSERVO_ESTIMATION_SIM
#include "sonoservo/estimation_sim/register.hpp"
#endif
#ifdef HAVE_SONOSERVO_IMAGING_SIM
#include "sonoservo/imaging_sim/register.hpp"
#endif
#ifdef HAVE_SONOSERVO_STEADY_ALLOCATOR
#include <sonoservo/runtime/steady_allocator.hpp>
#endif

int main(int argc, char** argv) {
#ifdef HAVE_SONOSERVO_STEADY_ALLOCATOR
  sonoservo::runtime::useSteadyAllocator();  // `sim` with images allocates the same buffers every frame
#endif
#ifdef HAVE_SONOSERVO_ESTIMATION_SIM
  sonoservo::estimation_sim::registerNormalSources();
#endif
#ifdef HAVE_SONOSERVO_IMAGING_SIM
  sonoservo::imaging_sim::registerImagingModes();
#endif
  CLI::App app{"sonoservo: ultrasound visual servoing on image moments (SI units: m, rad, s)"};
  app.require_subcommand(1);
  sonoservo::cli::addInspectCommand(app);
  sonoservo::cli::addFeaturesCommand(app);
  sonoservo::cli::addSimCommand(app);
  sonoservo::cli::addCampaignCommand(app);
#ifdef HAVE_SONOSERVO_GRAPH
  sonoservo::cli::addLaunchCommand(app);
  sonoservo::cli::addContainerCommand(app);
  sonoservo::cli::addTopicCommand(app);
#endif
#ifdef HAVE_SONOSERVO_RECORDING
  sonoservo::cli::addRecordCommand(app);
  sonoservo::cli::addPlayCommand(app);
#endif
#ifdef HAVE_SONOSERVO_BRIDGE
  sonoservo::cli::addBridgeCommand(app);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "sonoservo: error: " << e.what() << "\n";
    return sonoservo::cli::kUsageError;
  }
  return 0;
}
