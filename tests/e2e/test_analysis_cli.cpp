// rank, nullspace, velocity and velocity-ik through the real executable: contract keys and rules,
// closed forms (2R, planar 3R, PPP), identities (J N = 0, N^T N = I), errors and exit codes.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>

#include "run_cli.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_analysis_cli {

namespace {
using moro::test::run_cli;
using nlohmann::json;

const char* kArm23 =
    "name: arm23\njoints:\n  - {type: revolute, a: 2}\n  - {type: revolute, a: 3}\n";

json one(const moro::test::CliResult& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  return json::parse(r.out);
}

Eigen::MatrixXd matrix(const json& rows) {
  Eigen::MatrixXd M(rows.size(), rows.empty() ? 0 : rows[0].size());
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < rows[i].size(); ++j) M(i, j) = rows[i][j].get<double>();
  return M;
}

Eigen::VectorXd vec(const json& a) {
  Eigen::VectorXd v(a.size());
  for (size_t i = 0; i < a.size(); ++i) v(i) = a[i].get<double>();
  return v;
}

std::set<std::string> keys(const json& j) {
  std::set<std::string> k;
  for (auto it = j.begin(); it != j.end(); ++it) k.insert(it.key());
  return k;
}

TEST(RankCli, ContractKeysAndTwoLinkClosedForm) {
  const std::string arm = moro::test::temp_file(kArm23);
  const json j = one(run_cli({"rank", arm, "--q=0,pi/2", "--task=vx,vy", "--format=json"}));
  EXPECT_EQ(keys(j),
            (std::set<std::string>{"q", "task", "rank", "rank_max", "singular", "singular_values",
                                   "tolerance", "condition", "manipulability", "full_rank",
                                   "tolerance_source", "rank_max_method", "sigma_min", "frame",
                                   "inverse_condition"}));
  EXPECT_EQ(j["task"], json({"vx", "vy"}));
  EXPECT_NEAR(j["manipulability"].get<double>(), 6.0, 1e-13);  // a1 a2 |sin q2|
  EXPECT_EQ(j["rank"], 2);
  EXPECT_EQ(j["rank_max"], 2);
  EXPECT_EQ(j["singular"], false);
  const Eigen::VectorXd s = vec(j["singular_values"]);
  EXPECT_GE(s(0), s(1));
  EXPECT_NEAR(s(0) * s(1), 6.0, 1e-13);
  EXPECT_NEAR(j["condition"].get<double>(), s(0) / s(1), 1e-13);
  // Default tolerance 1e-10 S, S the longest lever arm seen: the distance from axis 1 to the
  // tool, sqrt(a1^2 + a2^2 + 2 a1 a2 cos q2), at most a1 + a2 = 5 (and near it over 64 samples).
  EXPECT_LE(j["tolerance"].get<double>(), 1e-10 * 5 * (1 + 1e-15));
  EXPECT_GE(j["tolerance"].get<double>(), 1e-10 * 4.5);
  EXPECT_EQ(j["tolerance_source"], "default");
  // sigma_min: the rank_max-th singular value (one kind of row, no prismatic joint: J's own).
  EXPECT_EQ(j["sigma_min"].get<double>(), s(1));

  const json z = one(run_cli({"rank", arm, "--q=0.4,0", "--task=vx,vy", "--format=json"}));
  EXPECT_EQ(z["manipulability"], 0);
  EXPECT_EQ(z["rank"], 1);
  EXPECT_EQ(z["singular"], true);
  EXPECT_TRUE(z["condition"].is_null());
}

TEST(RankCli, StreamRankDropsExactlyAtStretchedAndFolded) {
  const std::string arm = moro::test::temp_file(kArm23);
  const std::vector<double> q2s = {-3.141592653589793, -1.0, -1e-7, 0.0, 1e-7, 1.0, 3.0,
                                   3.141592653589793};
  std::string input;
  for (double q2 : q2s) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "0.3 %.17g\n", q2);
    input += buf;
  }
  const auto r = run_cli({"rank", arm, "--task=vx,vy", "--format=json"}, input);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto ls = moro::test::lines(r.out);
  ASSERT_EQ(ls.size(), q2s.size());
  for (size_t i = 0; i < ls.size(); ++i) {
    const json j = json::parse(ls[i]);
    const bool singular = std::abs(std::sin(q2s[i])) < 1e-12;
    EXPECT_EQ(j["rank"], singular ? 1 : 2) << q2s[i];
    EXPECT_EQ(j["singular"], singular) << q2s[i];
  }
}

TEST(RankCli, Planar3RNotSingularWhereMoroWouldSayFullRankLost) {
  const std::string r3 = moro::test::robot("planar_3r.yaml");
  const json a = one(run_cli({"rank", r3, "--q=0.2,0.8,-0.4", "--task=vx,vy", "--format=json"}));
  EXPECT_EQ(a["rank"], 2);
  EXPECT_EQ(a["singular"], false);
  const json b = one(run_cli(
      {"rank", r3, "--q=0.2,0.8,-0.4", "--task=vx,vy,vz", "--format=json", "--lost-directions"}));
  EXPECT_EQ(b["rank"], 2);
  EXPECT_EQ(b["rank_max"], 2);
  EXPECT_EQ(b["singular"], false);   // rank == rank_max
  EXPECT_EQ(b["full_rank"], false);  // rank < min(m, n): moro would call it singular
  EXPECT_TRUE(b["condition"].is_null());
  EXPECT_EQ(b["manipulability"], 0);
  // vz is out of reach everywhere, so it is not lost here: nothing is.
  EXPECT_EQ(b["lost_directions"].size(), 0u);
  EXPECT_EQ(b["singular_values"].size(), 3u);
  // Stretched (q2 = q3 = 0), the radial direction (cos q1, sin q1, 0) is lost, and only it.
  const json c = one(
      run_cli({"rank", r3, "--q=0.2,0,0", "--task=vx,vy,vz", "--format=json", "--lost-directions"}));
  EXPECT_EQ(c["rank"], 1);
  ASSERT_EQ(c["lost_directions"].size(), 1u);
  const json& u = c["lost_directions"][0];
  EXPECT_NEAR(std::abs(u[0].get<double>() * std::cos(0.2) + u[1].get<double>() * std::sin(0.2)),
              1.0, 1e-12);
  EXPECT_NEAR(u[2].get<double>(), 0.0, 1e-12);
}

TEST(RankCli, CartesianOrientationRankZeroAndGivenTolerance) {
  const json j = one(run_cli({"rank", moro::test::robot("cartesian_ppp.yaml"), "--q=0.1,0.2,0.3",
                              "--task=orientation", "--format=json"}));
  EXPECT_EQ(j["rank"], 0);
  EXPECT_EQ(j["rank_max"], 0);
  EXPECT_EQ(j["singular"], false);
  EXPECT_TRUE(j["condition"].is_null());
  const json t = one(run_cli({"rank", moro::test::robot("planar_2r.yaml"), "--q=0,0.5",
                              "--task=vx,vy", "--tol=10", "--format=json"}));
  EXPECT_EQ(t["tolerance"], 10);
  EXPECT_EQ(t["tolerance_source"], "given");
  EXPECT_EQ(t["rank"], 0);  // both sigmas of the unit 2R are below 10
}

TEST(RankCli, PointTargetAndTable) {
  const auto p = one(run_cli({"rank", moro::test::robot("planar_2r.yaml"), "--q=0,0", "--link=1",
                              "--point=0.5,0,0", "--task=vx,vy", "--format=json"}));
  EXPECT_EQ(p["target"], "point");
  EXPECT_EQ(p["link"], 1);
  EXPECT_EQ(p["rank_max"], 1);  // a point on link 1 moves with joint 1 only
  EXPECT_EQ(p["singular"], false);
  const auto t = run_cli({"rank", moro::test::robot("planar_2r.yaml"), "--q=0,0", "--task=vx,vy"});
  ASSERT_EQ(t.exit_code, 0);
  for (const char* s : {"sigma1", "sigma2", "rank_max", "lost directions", "  vx"})
    EXPECT_NE(t.out.find(s), std::string::npos) << s << "\n" << t.out;
}

TEST(NullspaceCli, ProjectionWithDegIsInDegreesPerSecond) {
  // Stanford arm (RRPRRR), position task: the rad/s projection, converted, is the deg/s one.
  const std::string arm = moro::test::robot("stanford_arm.yaml");
  const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.2, 0.7, 0.5, -0.4, 0.9, 0.3).finished();
  const Eigen::VectorXd qd = (Eigen::VectorXd(6) << 0.5, -1, 0.3, 2, 1, -0.5).finished();
  Eigen::VectorXd unit = Eigen::VectorXd::Constant(6, 180 / M_PI);
  unit(2) = 1;  // joint 3 is prismatic: never converted
  auto list = [](const Eigen::VectorXd& v) {
    std::string s;
    for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? "," : "") + std::to_string(v(i));
    return s;
  };
  const Eigen::VectorXd q_deg = q.cwiseProduct(unit), qd_deg = qd.cwiseProduct(unit);
  const json rad = one(run_cli({"nullspace", arm, "--task=position", "--format=json",
                                "--q=" + list(q), "--project=" + list(qd)}));
  const json deg = one(run_cli({"nullspace", arm, "--task=position", "--format=json", "--deg",
                                "--q=" + list(q_deg), "--project=" + list(qd_deg)}));
  EXPECT_LT((vec(deg["projection"]) - vec(rad["projection"]).cwiseProduct(unit)).norm(), 1e-6);
  EXPECT_LT((vec(deg["qd"]) - qd_deg).norm(), 1e-5);  // echoed as given (6 decimals)
}

TEST(NullspaceCli, SevenJointArmBasisAndProjection) {
  const std::string arm = moro::test::robot("kuka_lwr4.yaml");
  const std::string q = "--q=0.1,0.5,-0.3,1.2,0.4,-0.8,0.3";
  const auto r = run_cli({"nullspace", arm, q, "--format=json", "--project=1,2,3,4,5,6,7"});
  const json j = one(r);
  EXPECT_EQ(j["rank"], 6);
  EXPECT_EQ(j["dimension"], 1);
  ASSERT_EQ(j["basis"].size(), 1u);
  ASSERT_EQ(j["basis"][0].size(), 7u);
  const Eigen::MatrixXd J = matrix(one(run_cli({"jacobian", arm, q, "--format=json"}))["J"]);
  const Eigen::VectorXd N = vec(j["basis"][0]);
  EXPECT_LT((J * N).norm(), 1e-13);
  EXPECT_NEAR(N.norm(), 1.0, 1e-15);
  EXPECT_LT(j["residual"].get<double>(), 1e-13);
  // (I - J^+ J) qd with J^+ = J^T (J J^T)^-1.
  const Eigen::VectorXd qd = Eigen::VectorXd::LinSpaced(7, 1, 7);
  const Eigen::VectorXd expected = qd - J.transpose() * (J * J.transpose()).ldlt().solve(J * qd);
  EXPECT_LT((vec(j["projection"]) - expected).norm(), 1e-11);
  // Same input, same bytes.
  EXPECT_EQ(run_cli({"nullspace", arm, q, "--format=json", "--project=1,2,3,4,5,6,7"}).out, r.out);
}

TEST(NullspaceCli, OrthonormalBasisOfPositionTask) {
  const std::string arm = moro::test::robot("kuka_lwr4.yaml");
  const std::string q = "--q=0.3,-0.5,0.2,0.9,-0.4,0.6,0.1";
  const json j = one(run_cli({"nullspace", arm, q, "--task=position", "--format=json"}));
  EXPECT_EQ(j["dimension"], 4);
  Eigen::MatrixXd N(7, 4);
  for (int c = 0; c < 4; ++c) N.col(c) = vec(j["basis"][c]);
  EXPECT_LT((N.transpose() * N - Eigen::Matrix4d::Identity()).norm(), 1e-14);
  const Eigen::MatrixXd J = matrix(one(run_cli({"jacobian", arm, q, "--format=json"}))["J"]);
  EXPECT_LT((J.topRows(3) * N).norm(), 1e-13);
  const auto t = run_cli({"nullspace", arm, q, "--task=position"});
  for (const char* s : {"q1", "q7", "N1", "N4", "dimension 4"})
    EXPECT_NE(t.out.find(s), std::string::npos) << s;
}

TEST(VelocityCli, TwoLinkClosedForm) {
  const std::string arm = moro::test::temp_file(kArm23);
  // q = [0, pi/2], qd = [1, 0]: v = [-a1 s1 - a2 s12, a1 c1 + a2 c12] = [-3, 2].
  const json j =
      one(run_cli({"velocity", arm, "--q=0,pi/2", "--qd=1,0", "--task=vx,vy,wz", "--format=json"}));
  EXPECT_NEAR(j["v"][0].get<double>(), -3, 1e-15);
  EXPECT_NEAR(j["v"][1].get<double>(), 2, 1e-15);
  EXPECT_NEAR(j["v"][2].get<double>(), 1, 1e-15);
  const json d = one(
      run_cli({"velocity", arm, "--q=0,90", "--deg", "--qd=180,0", "--task=wz", "--format=json"}));
  EXPECT_NEAR(d["v"][0].get<double>(), M_PI, 1e-14);  // angular velocity in rad/s
}

TEST(VelocityIkCli, MinimumNormAndReachableToTolerance) {
  const std::string arm = moro::test::robot("kuka_lwr4.yaml");
  const std::string q = "--q=0.2,0.4,-0.1,1.0,0.3,-0.6,0.2";
  const Eigen::VectorXd v = (Eigen::VectorXd(6) << 0.1, -0.05, 0.2, 0.3, -0.1, 0.05).finished();
  const json j =
      one(run_cli({"velocity-ik", arm, q, "--v=0.1,-0.05,0.2,0.3,-0.1,0.05", "--format=json"}));
  const Eigen::MatrixXd J = matrix(one(run_cli({"jacobian", arm, q, "--format=json"}))["J"]);
  const Eigen::VectorXd closed = J.transpose() * (J * J.transpose()).ldlt().solve(v);
  EXPECT_LT((vec(j["qd"]) - closed).norm(), 1e-9 * closed.norm());
  EXPECT_LT((J * vec(j["qd"]) - v).norm(), 1e-9);
  EXPECT_EQ(j["within_tol"], true);
  EXPECT_EQ(j["method"], "pseudo-inverse");
  EXPECT_EQ(j["clipped"], json::array());
  const json d = one(run_cli({"velocity-ik", arm, q, "--v=0.1,-0.05,0.2,0.3,-0.1,0.05",
                              "--damping=0.1", "--format=json"}));
  const Eigen::VectorXd damped =
      J.transpose() * (J * J.transpose() + 0.01 * Eigen::MatrixXd::Identity(6, 6)).ldlt().solve(v);
  EXPECT_LT((vec(d["qd"]) - damped).norm(), 1e-12);
  EXPECT_EQ(d["method"], "damped least squares");
}

TEST(VelocityIkCli, LimitsAndFailIfUnreachable) {
  const std::string arm = moro::test::temp_file(kArm23);
  // J(0, pi/2) = [[-3, -3], [2, 0]]: v = (-3, 2) needs qd = (1, 0); clipping q1 to 0.5 halves v.
  const auto r = run_cli({"velocity-ik", arm, "--q=0,pi/2", "--task=vx,vy", "--v=-3,2",
                          "--qd-limits=-0.5:0.5,1", "--format=json", "--fail-if-unreachable"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("moro-cli: error:", 0), 0u);
  const json j = json::parse(r.out);  // the record is still complete
  EXPECT_EQ(j["clipped"], json({1}));
  EXPECT_NEAR(j["achieved"][0].get<double>(), -1.5, 1e-12);
  EXPECT_EQ(j["within_tol"], false);
  const auto ok = run_cli(
      {"velocity-ik", arm, "--q=0,pi/2", "--task=vx,vy", "--v=-3,2", "--fail-if-unreachable"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST(AnalysisCli, ErrorsAreOneLineWithTheContractExitCode) {
  const std::string r2 = moro::test::robot("planar_2r.yaml");
  struct Case {
    std::vector<std::string> args;
    int code;
    const char* mention;
  };
  const std::vector<Case> cases = {
      {{"rank", r2, "--q=0,0", "--task=vx,vq"}, 2, "--task"},
      {{"rank", r2, "--q=0,0", "--task=vx,vx"}, 2, "--task"},
      {{"rank", r2, "--q=0,0", "--tol=-1"}, 2, "--tol"},
      {{"rank", r2, "--q=0,0", "--tol=nan"}, 2, "--tol"},
      {{"rank", r2, "--q=0,0,0"}, 4, "--q"},
      {{"nullspace", r2, "--q=0,0", "--project=1"}, 2, "--project"},
      {{"velocity", r2, "--q=0,0"}, 2, "--qd"},
      {{"velocity", r2, "--q=0,0", "--qd=1,x"}, 2, "--qd"},
      {{"velocity-ik", r2, "--q=0,0", "--task=vx,vy", "--v=1"}, 2, "--v"},
      {{"velocity-ik", r2, "--q=0,0", "--task=vx,vy", "--v=1,0", "--damping=0"}, 2, "--damping"},
      {{"velocity-ik", r2, "--q=0,0", "--task=vx,vy", "--v=1,0", "--qd-limits=1,2,3"},
       2,
       "--qd-limits"},
      {{"velocity-ik", r2, "--q=0,0", "--task=vx,vy", "--v=1,0", "--qd-limits=2:1"},
       2,
       "--qd-limits"},
      {{"rank", r2, "--q=0,0", "--link=3", "--point=0,0,0"}, 2, "--link"},
  };
  for (const Case& c : cases) {
    const auto r = run_cli(c.args);
    EXPECT_EQ(r.exit_code, c.code) << c.args.back() << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args.back();
    EXPECT_EQ(r.err.rfind("moro-cli: error:", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.mention), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  // A bad stdin line: the records before it stay complete, exit 4 naming the line.
  const auto s = run_cli({"rank", r2, "--format=json"}, "0 0.5\n0.1 0.2\nfoo bar\n0 0\n");
  EXPECT_EQ(s.exit_code, 4);
  EXPECT_EQ(moro::test::lines(s.out).size(), 2u);
  EXPECT_NE(s.err.find("3"), std::string::npos) << s.err;
}

}  // namespace

}  // namespace unity_test_analysis_cli
