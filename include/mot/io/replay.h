#pragma once
// Replay: a run drawn in 3-D, in one self-contained HTML file (`mot run|sim FILE --out DIR --html`).
//
// The page is viewer/template.html with the viewer's JavaScript bundle (three.js, bundled by esbuild) and the
// replay data (JSON, format in viewer/README.md) inlined: no network at view time, openable from disk.
//
// The data of a run are computed from its log, on a private copy of the problem's model:
//   - the robot: every link posed from the logged q, at ≤ fps frames per second (the last row always kept);
//     drawn with the collision constraints' own shapes (mot/collision/robot_geometry.h: the URDF's
//     <collision> primitives, and capsules fitted between joint frames for a link with none);
//   - overlays: the CoM and its reference (CoM tasks), each Cartesian task's position and reference (world;
//     those restricted by `indices` to orientation rows are skipped), contact wrenches as arrows (mot sim's
//     <link>_fx… columns, or a force problem's solution), the support polygon (convex hull of the contact
//     links' boxes, links in contact only), the joints near (< 5 % of range) or at (< 1 %) a limit coloured,
//     and the world's boxes and planes (`world:`; a force problem's contacts stand on slabs tilted as their
//     frames);
//   - plots beside the view, linked to the time cursor: the tasks' errors (<task>_error), and the joints chosen
//     with `--joints` (or, by default, the five that came closest to a limit), with their limits.
// A force problem gives a one-frame replay of its initial configuration and solution. A run too long to keep
// its whole log in memory hands over its decimated rows (mot/io/run.h: RunOptions, at most 10,001 evenly spaced
// rows and the last): the frames and plots are drawn from those, the joints closest to a limit chosen among them.
#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "mot/io/log_writer.h"
#include "mot/io/problem_file.h"

namespace mot::io {

struct ReplayOptions {
  std::string title;                ///< the page's heading (default: the file's stem)
  double fps = 50;                  ///< frames per second of the animation (≥ 1)
  std::vector<std::string> joints;  ///< joints to plot (unknown names throw with suggestions); empty: automatic
  double ground_height = std::numeric_limits<double>::quiet_NaN();  ///< mot sim's ground; NaN: the robot's lowest point
};

/// The replay data of a velocity run's log (the columns of mot/io/run.h, and of mot/io/sim_run.h).
std::string replayJson(const LoadedProblem& problem, const Log& log, const ReplayOptions& options = {});
/// The replay data of a force problem's solution x (contacts.n() wrenches) at its initial configuration.
std::string replayJsonForce(const LoadedProblem& problem, const Eigen::VectorXd& x, const ReplayOptions& options = {});

/// Writes the page: `viewer_dir` holds template.html and viewer.js (the installed share/mot/viewer or the
/// build tree's copy). Throws std::runtime_error naming the missing asset or the unwritable file.
void writeReplayHtml(const std::string& path, const std::string& json, const std::string& viewer_dir);

}  // namespace mot::io
