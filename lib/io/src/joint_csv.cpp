#include "hriprox/io/joint_csv.hpp"

#include <fstream>

#include "hriprox/error.hpp"
#include "hriprox/io/csv.hpp"

namespace hriprox::io {

JointRows readJointRows(const std::string& path, const Skeleton& sk, JointColumns columns,
                        double angle_scale) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "a readable joint-trajectory CSV file");
  CsvReader csv(in, path);
  const std::size_t n = sk.coordinateCount();
  std::vector<std::size_t> coordinate_of;  // coordinate of each column after the first
  JointRows rows;
  rows.coordinate_count = n;
  bool first = true;
  while (csv.next()) {
    if (first) {
      const auto& header = csv.header();
      if (header.empty() || header.front() != "time")
        throw InputError(path, 1, "header", "a header line 'time,<coordinate>,...'");
      std::vector<unsigned char> seen(n, 0);
      for (std::size_t i = 1; i < header.size(); ++i) {
        const int c = sk.findCoordinate(header[i]);
        if (c < 0) {
          std::string list;
          for (const Coordinate& co : sk.coordinates()) list += (list.empty() ? "" : ", ") + co.name;
          throw InputError(path, 1, "column " + std::to_string(i + 1),
                           "a joint coordinate of model '" + sk.name + "' (" + list + "), got '" + header[i] + "'");
        }
        if (seen[static_cast<std::size_t>(c)])
          throw InputError(path, 1, "column " + std::to_string(i + 1),
                           "each coordinate once, got '" + header[i] + "' again");
        seen[static_cast<std::size_t>(c)] = 1;
        coordinate_of.push_back(static_cast<std::size_t>(c));
      }
      if (columns == JointColumns::Every)
        for (std::size_t c = 0; c < n; ++c)
          if (!seen[c])
            throw InputError(path, 1, "header", "a column for coordinate '" + sk.coordinates()[c].name + "'");
      first = false;
    }
    csv.expectFields(coordinate_of.size() + 1);
    const double t = csv.number(0, "time");
    if (!rows.times.empty() && !(t > rows.times.back()))
      throw InputError(path, csv.line(), "time",
                       "a time after the previous row's (" + std::to_string(rows.times.back()) + " s)");
    rows.times.push_back(t);
    rows.values.resize(rows.values.size() + n, 0.0);
    double* row = rows.values.data() + rows.values.size() - n;
    for (std::size_t i = 0; i < coordinate_of.size(); ++i) {
      const std::size_t c = coordinate_of[i];
      row[c] = csv.number(i + 1) * (sk.coordinates()[c].angular ? angle_scale : 1.0);
    }
  }
  if (rows.times.empty())
    throw InputError(path, csv.line(), "", "a header and at least one row of joint coordinates");
  return rows;
}

std::shared_ptr<scenario::JointTable> readJointCsv(const std::string& path, const Skeleton& sk,
                                                   double angle_scale) {
  JointRows rows = readJointRows(path, sk, JointColumns::Any, angle_scale);
  return std::make_shared<scenario::JointTable>(std::move(rows.times), std::move(rows.values),
                                                rows.coordinate_count);
}

}  // namespace hriprox::io
