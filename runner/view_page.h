// `mvdc view` (docs/viewer.md): one self-contained HTML page of a run's cases, a 3-D replay of the
// arm, the environment, the tool path, the force arrows and the virtual objects beside linked time
// plots. The page's script and style are the viewer bundle (viewer/, bundled by esbuild at build
// time); the run's data are embedded as JSON, so the page opens from disk with no server or network.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace mvdc::sim {

/// A run folder or a viewer bundle that cannot make a page; the message is the whole line
/// ("DIR: error: ..."), exit status 2 for a bad folder.
class ViewError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The viewer bundle: page.html (with the placeholders /*MVDC_CSS*/, /*MVDC_DATA*/, /*MVDC_JS*/),
/// viewer.js and viewer.css, as built into `dir`.
struct ViewerBundle {
  std::string html, js, css;
};

/// The folder the build wrote the bundle to (MVDC_VIEWER_DIR in the environment overrides it).
std::string viewer_bundle_dir();
/// Reads the bundle; throws std::runtime_error saying which file is missing and why (node, npm or
/// esbuild absent when mvdc was built).
ViewerBundle read_viewer_bundle(const std::string& dir);

/// The page of the cases' traces, RUN_DIR/<case>/trace.csv (cases without one are left out).
/// Throws ViewError when no case has a trace, or a trace is not a trace of its case.
std::string view_page(const std::vector<ScenarioCase>& cases, const std::string& run_dir, const std::string& title,
                      const ViewerBundle& bundle);

}  // namespace mvdc::sim
