// Plain-text tables for people: aligned columns with row and column labels.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace moro::cli {

// One number for a table: `precision` significant digits (default 6); round-off below 1e-14
// of `scale` shows as 0 (JSON output keeps every digit).
std::string table_number(double v, int precision, double scale = 0.0);

// A labelled matrix, right-aligned columns, ending with a newline. Empty row_labels or
// col_labels leave that header out.
std::string format_matrix(const Eigen::Ref<const Eigen::MatrixXd>& M,
                          const std::vector<std::string>& row_labels,
                          const std::vector<std::string>& col_labels, int precision,
                          const std::string& indent = "  ");

// "[0.1, 0.2]" with table_number formatting.
std::string format_vector(const Eigen::Ref<const Eigen::VectorXd>& v, int precision);

// A configuration (or joint values) "[0.1, 1.5707963267948966]": the shortest text that reads
// back to each value, so that a configuration copied from a table is the same configuration;
// `precision` significant digits when given (> 0).
std::string format_configuration(const Eigen::Ref<const Eigen::VectorXd>& q, int precision);

// q1..qn, or the names given.
std::vector<std::string> joint_labels(int n);

// vx, vy, vz, wx, wy, wz: the rows of a full Jacobian.
std::vector<std::string> row_labels();

}  // namespace moro::cli
