// Binding files: save/load round trip, fingerprint mismatch, broken files; the bind command.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/run_cli.h"
#include "common/shapes.h"
#include "dcshape/model/rig_presets.h"
#include "dcshape/weights/binding.h"

namespace dcshape {
namespace {

Document doc() {
  Document d;
  d.width = 100;
  d.height = 100;
  Path a;
  a.points = {{20, 50}, {40, 10}, {60, 90}, {80, 50}};
  d.paths = {a};
  return d;
}

Rig rig() {
  Rig r;
  r.handles = {PointHandle{{30, 30}, {}, 0, 1}, PointHandle{{70, 70}, {}, 0, 1}};
  return r;
}

std::string temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_" + name)).string();
}

TEST(Binding, MultilevelWarmStartReachesTheSameOptimum) {
  const Document d = testing::random_document(300, 300, 40, 11);
  const Rig r = grid_handles(d, 5);
  BindOptions plain, multi;
  plain.mesh.samples_per_segment = multi.mesh.samples_per_segment = 30;
  plain.mesh.merge_tolerance = multi.mesh.merge_tolerance = 1;  // fine, so that the coarse level is much smaller
  plain.mesh.merge_growth = multi.mesh.merge_growth = 0;
  plain.multilevel_above_vertices = 0;
  multi.multilevel_above_vertices = 1;  // always, whatever the mesh size
  BindReport rp, rm;
  Result<Binding> a = bind(d, r, plain, &rp), b = bind(d, r, multi, &rm);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->mesh.V.rows(), b->mesh.V.rows());
  EXPECT_EQ(rp.coarse_vertices, 0);
  EXPECT_GT(rm.coarse_vertices, 0);
  EXPECT_LT(rm.coarse_vertices, b->mesh.V.rows());
  EXPECT_LT(rm.kkt.max(), kKktTolerance);
  EXPECT_LT((a->vertex_weights - b->vertex_weights).cwiseAbs().maxCoeff(), 1e-9);
  int ia = 0, ib = 0;
  for (int x : rp.iterations) ia += x;
  for (int x : rm.iterations) ib += x;
  std::printf("active-set iterations: %d from the unconstrained minimizer, %d from the coarse mesh\n", ia, ib);
  EXPECT_LE(ib, ia);
}

TEST(Binding, StartingFromAnEarlierBindingReachesTheSameOptimum) {
  const Document d = testing::random_document(300, 300, 40, 11);
  const Rig nine = grid_handles(d, 9);
  Rig eight = nine;
  eight.handles.pop_back();
  Result<Binding> before = bind(d, eight);
  ASSERT_TRUE(before.ok()) << before.error().message;
  BindReport cold, warm;
  Result<Binding> a = bind(d, nine, {}, &cold);
  Result<Binding> b = bind(d, nine, {}, &warm, {}, "rig", &*before);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(cold.warm_handles, 0);
  EXPECT_EQ(warm.warm_handles, 8);  // the ninth handle is new: it starts from its unconstrained minimizer
  EXPECT_LT(warm.kkt.max(), kKktTolerance);
  EXPECT_LT((a->vertex_weights - b->vertex_weights).cwiseAbs().maxCoeff(), 1e-9);
  int ia = 0, ib = 0;
  for (int x : cold.iterations) ia += x;
  for (int x : warm.iterations) ib += x;
  std::printf("active-set iterations: %d cold, %d from the binding of eight handles\n", ia, ib);
  EXPECT_LT(ib, ia);
  // Another domain (a cage): nothing to start from.
  Rig caged = ellipse_cage(d, 8);
  BindReport other;
  Result<Binding> c = bind(d, caged, {}, &other, {}, "rig", &*before);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(other.warm_handles, 0);
}

TEST(Binding, SaveLoadRoundTripAndFingerprint) {
  BindOptions o;
  o.mesh.samples_per_segment = 20;
  Result<Binding> b = bind(doc(), rig(), o);
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_TRUE(b->matches(doc(), rig()));
  const std::string path = temp("b.dcbind");
  const Status saved = save_binding(*b, path);
  ASSERT_TRUE(saved.ok()) << saved.error().message;
  Result<Binding> l = load_binding(path);
  ASSERT_TRUE(l.ok()) << l.error().message;
  EXPECT_EQ(l->mesh.V, b->mesh.V);
  EXPECT_EQ(l->mesh.F, b->mesh.F);
  EXPECT_EQ(l->vertex_weights, b->vertex_weights);
  EXPECT_EQ(l->mesh.handle_vertex, b->mesh.handle_vertex);
  EXPECT_EQ(l->samples.size(), b->samples.size());
  EXPECT_EQ(l->fingerprint, b->fingerprint);
  EXPECT_EQ(l->options.mesh.samples_per_segment, 20);
  EXPECT_EQ(Eigen::MatrixXd(l->sample_weights), Eigen::MatrixXd(b->sample_weights));
  EXPECT_TRUE(l->matches(doc(), rig()));
  // Moving a control point or a handle's rest invalidates it; a handle's transform does not.
  Document moved = doc();
  moved.paths[0].points[1].x += 0.01;
  EXPECT_FALSE(l->matches(moved, rig()));
  Rig r2 = rig();
  r2.handles[1].rest.y += 1;
  EXPECT_FALSE(l->matches(doc(), r2));
  Rig r3 = rig();
  r3.handles[1].translate = {5, 5};
  r3.handles[0].rotate_deg = 10;
  EXPECT_TRUE(l->matches(doc(), r3));
  // Broken files are refused with the path in the message.
  { std::ofstream(path, std::ios::binary | std::ios::trunc) << "DCBIND01garbage"; }
  Result<Binding> bad = load_binding(path);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find(path), std::string::npos);
  std::filesystem::remove(path);
}

using testing::CliRun;
using testing::run_cli;

TEST(BindCli, RigInitThenBind) {
  const std::string xml = std::string("'") + DCSHAPE_DATA_DIR + "/examples/lady_bug.xml'";
  const std::string rig_path = temp("cage.json"), out = temp("lb.dcbind"), svg = temp("lb.svg"), obj = temp("lb.obj");
  CliRun r = run_cli("rig init " + xml + " --default-cage --margin 5 -o '" + rig_path + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_cli("bind " + xml + " --rig '" + rig_path + "' --samples 10 --merge-tolerance 6 -o '" + out +
              "' --mesh-svg '" + svg + "' --mesh-obj '" + obj + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* k : {"mesh_vertices", "handles", "mesh_seconds", "weights_seconds", "seconds_per_handle",
                        "peak_rss_mb", "kkt_residual", "min_weight", "max_weight", "max_row_sum_error"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["handles"], 4);
  EXPECT_LT(j["kkt_residual"].get<double>(), 1e-9);
  EXPECT_TRUE(load_binding(out).ok());
  EXPECT_GT(std::filesystem::file_size(svg), 1000u);
  EXPECT_GT(std::filesystem::file_size(obj), 1000u);
  for (const auto& f : {rig_path, out, svg, obj}) std::filesystem::remove(f);
}

TEST(BindCli, BadInputExits1AndUsageErrors2) {
  const std::string xml = std::string("'") + DCSHAPE_DATA_DIR + "/examples/poivron.xml'";
  const std::string rig_path = temp("bad.json");
  CliRun r = run_cli("bind " + xml + " --rig /nonexistent/rig.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("/nonexistent/rig.json"), std::string::npos);
  auto with_rig = [&](const std::string& text) {
    { std::ofstream(rig_path) << text; }
    return run_cli("bind " + xml + " --rig '" + rig_path + "' --samples 5");
  };
  for (const char* text : {R"({"version": 1})", R"({"version": 1, "handles": [{"rest": [-900, 0]}]})",
                           R"({"version": 1, "handles": [{"rest": [100, 100]}, {"rest": [100, 100]}]})",
                           R"({"version": 1, "cage": {"rest": [[0, 0], [500, 500], [500, 0], [0, 600]]}})",
                           R"({"version": 1, "cage": {"rest": [[0, 0], [500, 0], [600, 0]]}})", "{broken"}) {
    r = with_rig(text);
    EXPECT_EQ(r.status, 1) << text;
    EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
  }
  EXPECT_EQ(run_cli("bind " + xml).status, 2);
  EXPECT_EQ(run_cli("rig init " + xml + " -o '" + rig_path + "'").status, 2);
  EXPECT_EQ(run_cli("rig init " + xml + " --points 1,x -o '" + rig_path + "'").status, 2);
  // The reason names the handle, where it is and what is wrong.
  r = with_rig(R"({"version": 1, "handles": [{"rest": [100, 100]}, {"rest": [-900, 40]}]})");
  EXPECT_NE(r.err.find("handle 1 (handles[1].rest) at (-900, 40) is outside the domain"), std::string::npos) << r.err;
  std::filesystem::remove(rig_path);
}

TEST(BindCli, FiguresMergeTolerancesAndPartitionOfUnity) {
  const std::string xml = std::string("'") + DCSHAPE_DATA_DIR + "/examples/poivron.xml'";
  const std::string rig_path = temp("grid.json");
  ASSERT_EQ(run_cli("rig init " + xml + " --random 6 --seed 3 -o '" + rig_path + "'").status, 0);
  auto bind_json = [&](const std::string& flags) {
    CliRun r = run_cli("bind " + xml + " --rig '" + rig_path + "' --json " + (flags.find("--samples") == std::string::npos ? "--samples 20 " : "") + flags);
    EXPECT_EQ(r.status, 0) << r.err;
    return r.status == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
  };
  const nlohmann::json d = bind_json("");
  ASSERT_TRUE(d.contains("bind_seconds"));
  // One meaning: binding time per handle is meshing and weights together, as in bench table1.
  EXPECT_DOUBLE_EQ(d["bind_seconds"].get<double>(), d["mesh_seconds"].get<double>() + d["weights_seconds"].get<double>());
  EXPECT_DOUBLE_EQ(d["seconds_per_handle"].get<double>(), d["bind_seconds"].get<double>() / 6);
  EXPECT_DOUBLE_EQ(d["weights_seconds_per_handle"].get<double>(), d["weights_seconds"].get<double>() / 6);
  EXPECT_EQ(d["partition_of_unity"], "normalize");
  EXPECT_GT(d["max_row_sum_error"].get<double>(), 1e-3);
  // --merge-tolerance alone holds everywhere: the same mesh as with --merge-growth 0.
  const nlohmann::json fixed = bind_json("--merge-tolerance 2");
  const nlohmann::json zero = bind_json("--merge-tolerance 2 --merge-growth 0");
  EXPECT_EQ(fixed["mesh_vertices"], zero["mesh_vertices"]);
  EXPECT_GT(fixed["mesh_vertices"].get<int>(), d["mesh_vertices"].get<int>());  // the default grows away from the handles
  const nlohmann::json grown = bind_json("--merge-tolerance 2 --merge-growth 0.2");
  EXPECT_EQ(grown["mesh_vertices"], d["mesh_vertices"]);
  // Every sample a vertex: each joint's two samples are one vertex, counted once.
  const nlohmann::json all = bind_json("--merge-tolerance 0 --samples 4");
  EXPECT_LT(all["sample_vertices"].get<int>(), all["samples"].get<int>());
  // (at most one repeat per segment: its first sample, the last of the segment before)
  EXPECT_GE(all["sample_vertices"].get<int>(), all["samples"].get<int>() - 109);
  // The joint solve: rows sum to one without normalizing.
  const nlohmann::json joint = bind_json("--partition-of-unity joint");
  EXPECT_EQ(joint["partition_of_unity"], "joint");
  EXPECT_LT(joint["max_row_sum_error"].get<double>(), 1e-12);
  EXPECT_LT(joint["kkt_residual"].get<double>(), 1e-9);
  EXPECT_GT(joint["joint_iterations"].get<int>(), 0);
  EXPECT_EQ(run_cli("bind " + xml + " --rig '" + rig_path + "' --partition-of-unity sometimes").status, 2);
  // rig init --random and --cluster are deterministic.
  const std::string again = temp("grid2.json");
  ASSERT_EQ(run_cli("rig init " + xml + " --random 6 --seed 3 -o '" + again + "'").status, 0);
  std::ifstream a(rig_path), b(again);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}), std::string(std::istreambuf_iterator<char>(b), {}));
  ASSERT_EQ(run_cli("rig init " + xml + " --cluster 5 -o '" + again + "'").status, 0);
  for (const auto& f : {rig_path, again}) std::filesystem::remove(f);
}
}  // namespace
}  // namespace dcshape
