// The robot model: an immutable classic-DH table with base and tool frames.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace moro {

enum class JointType { Revolute, Prismatic };

// Which DH transform the table's rows mean (docs/robot-file.md shows both side by side).
//   Classic (Denavit-Hartenberg 1955, Spong, Siciliano): A_i = Rz(theta_i) Tz(d_i) Tx(a) Rx(alpha);
//     joint i turns about / slides along z_{i-1}.
//   Modified (Craig 1986): A_i = Rx(alpha) Tx(a) Rz(theta_i) Tz(d_i), where the row's a and alpha
//     are the values Craig writes a_{i-1}, alpha_{i-1}; joint i turns about / slides along z_i.
enum class Convention { Classic, Modified };

// Closed interval [lo, hi] of a joint value q_i (rad for revolute, length unit for prismatic).
struct Limits {
  double lo = 0;
  double hi = 0;
};

// One DH row, taking frame {i-1} to {i} by the robot's Convention (classic:
// A_i = Rz(theta_i) Tz(d_i) Tx(a) Rx(alpha); modified: A_i = Rx(alpha) Tx(a) Rz(theta_i) Tz(d_i)).
// Revolute: theta_i = q_i + theta.  Prismatic: d_i = q_i + d.  Angles in rad, lengths as written.
struct DHJoint {
  JointType type = JointType::Revolute;
  double a = 0;
  double alpha = 0;
  double d = 0;
  double theta = 0;
  std::optional<Limits> limits;
  std::optional<Eigen::Vector3d> com;  // centre of mass of link i, coordinates in frame {i}
  std::string name;
};

// Cosine and sine of the constant DH angles of a row, with multiples of pi/2 made exact so that
// structural zeros of J stay exactly zero (cos(pi/2) -> 0, not 6e-17). Robot::trig(i) gives them.
struct DHTrig {
  double ca, sa;  // alpha
  double ct, st;  // theta: the offset for revolute joints, the fixed angle for prismatic ones
};

class Robot;

namespace detail {
// One DH row as the forward pass and the Jacobian fill read it (internal to the library): the
// row's constants in one record, and bits for the products that are exact zeros or ones, so
// that the per-joint branches test bits instead of comparing doubles.
struct ChainRow {
  enum : unsigned {
    kPrismatic = 1,  // the joint slides: theta fixed, d_i = q + d
    kOffset = 2,     // revolute, with a theta offset whose cos is not exactly 1 or sin not 0
    kTwistSin0 = 4,  // sin alpha is exactly 0
    kTwistCos0 = 8,  // cos alpha is exactly 0 (and sin alpha not)
    kHasA = 16,      // a != 0
    kHasD = 32,      // revolute and d != 0 (a prismatic d_i is tested at each configuration)
  };
  DHTrig trig;
  double a, d;
  unsigned flags;
};
// The robot's rows 0..n-1.
inline const ChainRow* chain_rows(const Robot& robot);
}  // namespace detail

// An immutable, validated serial robot. Joints and links are numbered 1..n as in the DH table;
// frame {0} is the base frame, placed in the world by base(); the tool frame is tool() in {n}.
// Frame {k} is fixed to link k in both conventions; joint i's axis is z_{i-1} (classic) or z_i
// (modified).
class Robot {
 public:
  // Throws std::invalid_argument ("expected ..., got ...") on an empty table, a parameter, limit
  // or com coordinate that is not finite or beyond 1e100 in magnitude, limits with lo > hi, or a
  // base/tool that is not a rigid transform.
  explicit Robot(std::vector<DHJoint> joints, std::string name = "",
                 const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity(),
                 const Eigen::Isometry3d& tool = Eigen::Isometry3d::Identity(),
                 Convention convention = Convention::Classic);

  int dof() const { return static_cast<int>(joints_.size()); }
  const std::string& name() const { return name_; }
  const std::vector<DHJoint>& joints() const { return joints_; }
  // Joint i, 1-based (1..n); throws std::out_of_range otherwise.
  const DHJoint& joint(int i) const;
  bool is_revolute(int i) const { return joint(i).type == JointType::Revolute; }
  const Eigen::Isometry3d& base() const { return base_; }  // pose of {0} in the world
  const Eigen::Isometry3d& tool() const { return tool_; }  // pose of the tool frame in {n}
  bool has_base() const { return has_base_; }
  bool has_tool() const { return has_tool_; }
  Convention convention() const { return convention_; }

  // Cosine and sine of the constant DH angles of row i (0-based index!), exact at multiples of
  // pi/2 (DHTrig).
  using Trig = DHTrig;
  const Trig& trig(int row) const { return chain_[static_cast<size_t>(row)].trig; }

  // Throws std::invalid_argument "expected N joint values, got M" if q has the wrong size.
  void check_configuration_size(Eigen::Index size) const;

 private:
  std::vector<DHJoint> joints_;
  std::vector<detail::ChainRow> chain_;  // one per joint, in order
  friend const detail::ChainRow* detail::chain_rows(const Robot& robot);
  std::string name_;
  Eigen::Isometry3d base_;
  Eigen::Isometry3d tool_;
  bool has_base_ = false;
  bool has_tool_ = false;
  Convention convention_ = Convention::Classic;
};

inline const detail::ChainRow* detail::chain_rows(const Robot& robot) {
  return robot.chain_.data();
}

// cos/sin of x with results made exact at multiples of pi/2 (within 1e-12 rad).
void exact_sincos(double x, double& s, double& c);

// Throws std::invalid_argument unless T is rigid: orthonormal rotation (1e-9), det +1, last
// row 0 0 0 1. `what` names the matrix in the message.
void check_rigid(const Eigen::Matrix4d& T, const std::string& what);

}  // namespace moro
