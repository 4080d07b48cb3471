// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli export: the scene's arm as MJCF (MuJoCo) and URDF.
#include <memory>
#include <ostream>

#include "app/cli/cli.hpp"
#include "app/cli/cli_options.hpp"
#include "app/cli/command.hpp"
#include "posturelab/core/atomic_file.hpp"
#include "posturelab/io/mjcf_export.hpp"
#include "posturelab/io/urdf_export.hpp"

namespace posturelab::cli {
namespace {

struct ExportOptions {
  std::string scenePath;
  std::string mjcf;  ///< empty: not written
  std::string urdf;  ///< empty: not written
};

int badInput(std::ostream& err, const std::string& reason) {
  err << "posturelab-cli export: " << reason << "\n";
  return kExitBadInput;
}

int runExport(const ExportOptions& options, const CommandIo& io) {
  if (options.mjcf.empty() && options.urdf.empty()) return badInput(io.err, "give --mjcf FILE.xml, --urdf FILE.urdf or both");
  auto scene = loadSceneArgument(options.scenePath, io.in);
  if (!scene) return badInput(io.err, scene.error());
  StagedFiles files;  // both files or neither
  if (!options.mjcf.empty()) {
    const auto text = sceneToMjcf(*scene);
    if (!text) return badInput(io.err, text.error());
    if (auto staged = files.stage(options.mjcf, *text); !staged) return badInput(io.err, staged.error());
  }
  if (!options.urdf.empty()) {
    const auto text = sceneToUrdf(*scene);
    if (!text) return badInput(io.err, text.error());
    if (auto staged = files.stage(options.urdf, *text); !staged) return badInput(io.err, staged.error());
  }
  if (auto committed = files.commit(); !committed) return badInput(io.err, committed.error());
  if (!options.mjcf.empty()) io.out << options.mjcf << ": MJCF, " << scene->links() << " links\n";
  if (!options.urdf.empty()) io.out << options.urdf << ": URDF, " << scene->links() << " links\n";
  return kExitOk;
}

}  // namespace

CommandAction defineExport(CLI::App& command) {
  auto options = std::make_shared<ExportOptions>();
  addSceneArgument(command, options->scenePath);
  command.add_option("--mjcf", options->mjcf,
                     "write the arm as a MuJoCo model: bodies with hinge joints about z, the "
                     "scene's masses, centres of mass, inertias, friction as damping, gravity, "
                     "obstacles as static geoms")
      ->option_text("FILE.xml");
  command.add_option("--urdf", options->urdf,
                     "write the arm as a URDF robot: revolute joints about z, the scene's masses, "
                     "centres of mass, inertias and friction")
      ->option_text("FILE.urdf");
  command.footer("Files are written atomically. MuJoCo's XML loader refuses chains deeper than about 100 bodies.");
  return [options](const CommandIo& io) { return runExport(*options, io); };
}

}  // namespace posturelab::cli
