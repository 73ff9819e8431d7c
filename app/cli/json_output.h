// Output helpers the ballcloth-cli subcommands share: Eigen values as JSON arrays and as text for
// people, and one way to report a failure (stderr always; with --json also {"ok": false, "error"}
// on stdout, so that scripts parsing stdout see it).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <string_view>

#include "app/cli/command.h"

namespace ballcloth::cli {

nlohmann::json toJson(const Eigen::Vector2d& v);  // [x, y]
nlohmann::json toJson(const Eigen::Vector3d& v);  // [x, y, z]
nlohmann::json toJson(const Eigen::Matrix2d& m);  // row-major [[m00, m01], [m10, m11]]

// Pretty JSON (2-space indent) and a newline.
void printJson(std::ostream& out, const nlohmann::json& j);

// "(x, y)" / "(x, y, z)" with a fixed number of decimals.
std::string formatVector(const Eigen::Vector2d& v, int decimals = 3);
std::string formatVector(const Eigen::Vector3d& v, int decimals = 3);

// Writes "ballcloth-cli <command>: <message>" to io.err and, when json, {"ok": false, "error":
// message} with the fields of `data` (the failure as data, for a program that reads it) to io.out;
// returns status.
int reportFailure(Io& io, std::string_view command, const std::string& message, int status,
                  bool json, const nlohmann::json& data = nlohmann::json::object());

}  // namespace ballcloth::cli
