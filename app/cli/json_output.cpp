#include "app/cli/json_output.h"

#include <iomanip>
#include <sstream>

namespace ballcloth::cli {
namespace {

template <int N>
std::string formatCoefficients(const Eigen::Matrix<double, N, 1>& v, int decimals) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(decimals) << "(";
  for (int i = 0; i < N; ++i) s << (i ? ", " : "") << v[i];
  s << ")";
  return s.str();
}

}  // namespace

nlohmann::json toJson(const Eigen::Vector2d& v) { return nlohmann::json::array({v.x(), v.y()}); }

nlohmann::json toJson(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

nlohmann::json toJson(const Eigen::Matrix2d& m) {
  return nlohmann::json::array(
      {nlohmann::json::array({m(0, 0), m(0, 1)}), nlohmann::json::array({m(1, 0), m(1, 1)})});
}

void printJson(std::ostream& out, const nlohmann::json& j) { out << j.dump(2) << "\n"; }

std::string formatVector(const Eigen::Vector2d& v, int decimals) {
  return formatCoefficients<2>(v, decimals);
}

std::string formatVector(const Eigen::Vector3d& v, int decimals) {
  return formatCoefficients<3>(v, decimals);
}

int reportFailure(Io& io, std::string_view command, const std::string& message, int status,
                  bool json, const nlohmann::json& data) {
  io.err << "ballcloth-cli " << command << ": " << message << "\n";
  if (json) {
    nlohmann::json j = {{"ok", false}, {"error", message}};
    j.update(data);
    printJson(io.out, j);
  }
  return status;
}

}  // namespace ballcloth::cli
