#include "table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace moro::cli {

std::string table_number(double v, int precision, double scale) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::abs(v) < 1e-14 * std::max(1.0, std::abs(scale))) v = 0;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", precision > 0 ? precision : 6, v + 0.0);
  return buf;
}

std::string format_matrix(const Eigen::Ref<const Eigen::MatrixXd>& M,
                          const std::vector<std::string>& row_labels,
                          const std::vector<std::string>& col_labels, int precision,
                          const std::string& indent) {
  const double scale = M.size() ? M.cwiseAbs().maxCoeff() : 1.0;
  std::vector<std::vector<std::string>> cells(static_cast<size_t>(M.rows()));
  size_t width = 0;
  for (const auto& c : col_labels) width = std::max(width, c.size());
  for (Eigen::Index r = 0; r < M.rows(); ++r)
    for (Eigen::Index c = 0; c < M.cols(); ++c) {
      cells[static_cast<size_t>(r)].push_back(table_number(M(r, c), precision, scale));
      width = std::max(width, cells[static_cast<size_t>(r)].back().size());
    }
  size_t label_width = 0;
  for (const auto& l : row_labels) label_width = std::max(label_width, l.size());
  auto pad = [](const std::string& s, size_t w) { return std::string(w - std::min(w, s.size()), ' ') + s; };
  std::string out;
  if (!col_labels.empty()) {
    out += indent + std::string(label_width, ' ');
    for (const auto& c : col_labels) out += "  " + pad(c, width);
    out += '\n';
  }
  for (size_t r = 0; r < cells.size(); ++r) {
    out += indent;
    if (!row_labels.empty()) {
      const std::string& l = r < row_labels.size() ? row_labels[r] : std::string();
      out += l + std::string(label_width - l.size(), ' ');
    }
    for (const auto& cell : cells[r]) out += "  " + pad(cell, width);
    out += '\n';
  }
  return out;
}

std::string format_vector(const Eigen::Ref<const Eigen::VectorXd>& v, int precision) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) out += ", ";
    out += table_number(v(i), precision);
  }
  return out + "]";
}

std::vector<std::string> joint_labels(int n) {
  std::vector<std::string> out;
  for (int i = 1; i <= n; ++i) out.push_back("q" + std::to_string(i));
  return out;
}

}  // namespace moro::cli
