// modus: build motion graphs and plan scenarios from files.
// Exit codes: 0 solved / done, 1 no solution within the limits, 2 bad input, 3 internal error.
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "arguments.hpp"
#include "modus/core/input_error.hpp"
#include "modus/io/bvh.hpp"
#include "modus/io/graph_file.hpp"
#include "modus/io/manifest_json.hpp"
#include "modus/io/mannequin_glb.hpp"
#include "modus/io/motion_import.hpp"
#include "modus/io/report_json.hpp"
#include "modus/io/scene_json.hpp"
#include "modus/session/planning_session.hpp"
#include "modus/skills/locomotion_skill.hpp"
#include "modus/viz/graph_plots.hpp"

#ifndef MODUS_SOURCE_DIR
#define MODUS_SOURCE_DIR "."
#endif

namespace fs = std::filesystem;
using modus::InputError;
using modus::cli::Arguments;
using modus::cli::UsageError;

namespace {

const char* kUsage = R"(usage:
  modus graph [--bvh FILE ...] [--manifest FILE] [--threshold M] [--deform-angles A,B,...|none]
              [--deform-quality M2] [--out GRAPH] [--plot DIR] [--json]
  modus plan SCENE.json [--bvh FILE ...] [--manifest FILE] [--graph GRAPH] [--seed N] [--time-limit SECONDS]
             [--goal X,Z] [--solutions N] [--cull-max N] [--cull-cell M] [--no-culling] [--no-deformations]
             [--progress] [--tree-out FILE] [--bvh-out FILE] [--out FILE] [--json]
  modus mannequin --out FILE.glb [--bvh FILE ...] [--manifest FILE]
  modus help

The database is the manifest's clips (default: assets/mocap/cmu69.json, data in data/mocap/),
or the BVH files given with --bvh, which replace it.
Exit codes: 0 done, 1 no solution within the limits, 2 bad input, 3 internal error.
)";

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot read the file (" + std::string(std::strerror(errno)) + ")");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  if (!out || !out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())))
    throw InputError(path, 0, "cannot write the file");
}

// The repository root: MODUS_ROOT, else the source tree this binary was built from.
fs::path repository_root() {
  if (const char* env = std::getenv("MODUS_ROOT")) return env;
  return MODUS_SOURCE_DIR;
}

void load_database(modus::PlanningSession& session, const Arguments& args, bool quiet) {
  const auto bvh = args.all("bvh");
  if (!bvh.empty()) {
    for (const std::string& path : bvh) session.add_clip(path, fs::path(path).stem().string(), read_file(path));
  } else {
    const std::string manifest_path = args.value("manifest", (repository_root() / "assets/mocap/cmu69.json").string());
    const modus::Manifest m = modus::parse_manifest_json(read_file(manifest_path), manifest_path);
    const fs::path dir = repository_root() / m.data_dir;
    for (const modus::ManifestClip& c : m.clips) {
      const fs::path file = dir / c.file;
      if (!fs::exists(file))
        throw InputError(file.string(), 0, "missing: run `make data` (or `make test`) to set up the default database");
      modus::ImportOptions options;
      options.unit_m = m.unit_m;
      options.first_frame = c.first_frame;
      options.last_frame = c.last_frame;
      session.add_clip(file.string(), c.label, read_file(file.string()), options);
    }
  }
  if (!quiet)
    for (const std::string& w : session.clips().warnings) std::cerr << "warning: " << w << "\n";
}

std::vector<uint8_t> read_bytes(const std::string& path) {
  const std::string s = read_file(path);
  return {s.begin(), s.end()};
}

// Builds the graph, or loads it with --graph FILE.
void make_graph(modus::PlanningSession& session, const Arguments& args);

modus::GraphParams graph_params(const Arguments& args) {
  modus::GraphParams p;
  p.transition_threshold_m = args.number("threshold", p.transition_threshold_m, 0.001, 1.0);
  p.deformation_quality_max_m2 = args.number("deform-quality", p.deformation_quality_max_m2, 0.0, 1.0);
  if (args.has("deform-angles")) {
    // Degrees, comma-separated; "none" for no deformations.
    const std::string list = args.value("deform-angles", "");
    p.deformation_angles_deg.clear();
    if (list != "none") {
      std::stringstream in(list);
      std::string item;
      while (std::getline(in, item, ',')) {
        double v = 0;
        if (!modus::cli::parse_double(item, v) || !(std::abs(v) <= 10.0))
          throw UsageError("--deform-angles takes degrees (at most 10) separated by commas, or none; not '" + item +
                           "'");
        p.deformation_angles_deg.push_back(v);
      }
    }
  }
  return p;
}

void make_graph(modus::PlanningSession& session, const Arguments& args) {
  if (args.has("graph"))
    session.load_graph(read_bytes(args.value("graph", "")), args.value("graph", ""));
  else
    session.build_graph(graph_params(args));
}

int command_graph(const Arguments& args) {
  modus::PlanningSession session;
  load_database(session, args, false);
  make_graph(session, args);
  const modus::CharacterLibrary& character = session.character();
  if (args.has("out")) {
    const auto bytes = modus::save_graph(character.graph(), character.database());
    write_file(args.value("out", ""), std::string(bytes.begin(), bytes.end()));
  }
  if (args.has("plot")) {
    const fs::path dir = args.value("plot", "");
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError(dir.string(), 0, "cannot create the folder (" + ec.message() + ")");
    const modus::GraphPlots plots = modus::make_graph_plots(character.database(), character.graph());
    write_file((dir / "deformation_fan.svg").string(), plots.deformation_fan);
    write_file((dir / "foot_drift.svg").string(), plots.foot_drift);
    write_file((dir / "graph.svg").string(), plots.graph);
  }
  const nlohmann::json j = modus::graph_summary_json(character);
  if (args.has("json")) {
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "clips " << j["clips"] << ", frames " << j["frames"] << " at " << j["fps"] << " fps\n"
              << "graph: " << j["nodes"] << " nodes, " << j["edges"] << " edges (" << j["transition_edges"]
              << " transitions, mean error " << j["transition_error_mean_m"] << " m)\n"
              << "built in " << j["build_ms"] << " ms\n";
  }
  return 0;
}

int command_plan(const Arguments& args) {
  if (args.positional().size() != 1) throw UsageError("plan needs one scene file");
  const std::string scene_path = args.positional()[0];
  modus::PlanningSession session;
  const modus::SceneFile file = modus::read_scene_file(read_file(scene_path), scene_path, session.skills().names());
  load_database(session, args, args.has("json"));
  make_graph(session, args);
  session.set_scene(file.scene);
  session.set_task(file.task.value_or(modus::locomotion_task()));

  modus::PlanRequest request;
  request.query = file.query;
  request.seed = static_cast<uint64_t>(args.number("seed", 1, 0, 9e15));
  request.budget.time_limit_s = args.number("time-limit", 10.0, 0.001, 3600.0);
  request.budget.max_solutions = static_cast<int>(args.number("solutions", 1, 1, 1000));
  request.skills.locomotion.use_deformations = !args.has("no-deformations");
  modus::SearchParams& search = request.search;
  if (args.has("no-culling")) search.cull_max_nodes = 0;
  search.cull_max_nodes = static_cast<int>(args.number("cull-max", search.cull_max_nodes, 0, 1e6));
  search.cull_cell_m = args.number("cull-cell", search.cull_cell_m, 0.05, 100.0);
  if (args.has("progress"))
    request.budget.progress = [](const modus::PlanProgress& p) {
      std::fprintf(stderr, "progress: %ld expansions, frontier %ld, %.2f m from the goal, %d solutions, %.0f ms\n",
                   p.expansions, p.frontier, p.best_distance_m, p.solutions, p.elapsed_ms);
    };
  if (args.has("goal")) {
    const std::string g = args.value("goal", "");
    const size_t comma = g.find(',');
    modus::Goal& goal = request.query.goal;
    if (comma == std::string::npos || !modus::cli::parse_double(g.substr(0, comma), goal.x) ||
        !modus::cli::parse_double(g.substr(comma + 1), goal.z) || !std::isfinite(goal.x) || !std::isfinite(goal.z))
      throw UsageError("--goal takes X,Z in metres, not '" + g + "'");
  }
  const modus::PlanReport& report = session.plan(request);
  const modus::Skeleton& skeleton = session.character().skeleton();
  const nlohmann::json j = modus::plan_summary_json(report);

  if (args.has("tree-out")) write_file(args.value("tree-out", ""), modus::search_tree_json(report).dump() + "\n");
  if (report.result.success && args.has("out"))
    write_file(args.value("out", ""), modus::plan_json(report, skeleton).dump() + "\n");
  if (report.result.success && args.has("bvh-out"))
    write_file(args.value("bvh-out", ""), modus::write_bvh(modus::export_bvh(skeleton, report.motion)));
  if (args.has("json")) {
    std::cout << j.dump() << "\n";
  } else if (report.result.success) {
    std::cout << "solved: " << j["frames"] << " frames (" << j["duration_s"] << " s) in " << j["plan_ms"] << " ms, "
              << j["expansions"] << " expansions; goal error " << j["goal_error_m"] << " m, collisions "
              << j["collisions"] << "\n";
  }
  if (!report.result.success) {
    std::cerr << "no solution: " << report.result.reason << "\n";
    return 1;
  }
  return 0;
}

int command_mannequin(const Arguments& args) {
  if (!args.has("out")) throw UsageError("mannequin needs --out FILE.glb");
  modus::PlanningSession session;
  load_database(session, args, false);
  const modus::Skeleton& skeleton = session.clips().skeleton;
  const modus::JointMap joints(skeleton);
  const auto glb = modus::make_mannequin_glb(skeleton, joints, modus::make_body_model(skeleton, joints));
  write_file(args.value("out", ""), std::string(glb.begin(), glb.end()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string command = argc > 1 ? argv[1] : "help";
  try {
    const std::vector<std::string> common = {"bvh",   "manifest",      "threshold",
                                             "graph", "deform-angles", "deform-quality"};
    auto with = [&](std::vector<std::string> extra) {
      extra.insert(extra.end(), common.begin(), common.end());
      return extra;
    };
    if (command == "graph") return command_graph(Arguments(argc, argv, 2, with({"out", "plot"}), {"json"}));
    if (command == "plan")
      return command_plan(Arguments(
          argc, argv, 2,
          with({"seed", "time-limit", "bvh-out", "out", "goal", "solutions", "cull-max", "cull-cell", "tree-out"}),
          {"json", "progress", "no-culling", "no-deformations"}));
    if (command == "mannequin") return command_mannequin(Arguments(argc, argv, 2, with({"out"}), {}));
    if (command == "help" || command == "--help" || command == "-h") {
      std::cout << kUsage;
      return 0;
    }
    throw UsageError("unknown command '" + command + "'");
  } catch (const UsageError& e) {
    std::cerr << "modus: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const InputError& e) {
    std::cerr << "modus: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "modus: internal error: " << e.what() << "\n";
    return 3;
  }
}
