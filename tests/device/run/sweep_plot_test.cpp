#include "device/run/sweep_plot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/device/run/sweep_rows_support.h"

namespace ballcloth::device {
namespace {

namespace fs = std::filesystem;

std::string fileText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path freshDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("ballcloth-sweep-plot-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The files are what their names say (PNG signature, an SVG document), and the SVG holds the
// title, the axis labels and one legend entry per series in the table, and no other.
TEST(SweepPlot, WritesValidPngAndSvgWithTheSeriesOfTheTable) {
  const fs::path dir = freshDir("both");
  SweepPlotInput input;
  input.rows = {sweepRow(0.1, 1, false, 0.5, 0.09), sweepRow(0.1, 2, false, 0.6, 0.1),
                sweepRow(10, 1, false, 8.0, 9.5), sweepRow(10, 1, true, 8.5, 9.9)};
  input.model = {SweepTargetPlan{true, {}, 0.1, 0.5, false, 8, 0.55, 0.1},
                 SweepTargetPlan{true, {}, 10, 0.5, false, 8, 8.7, 10}};
  input.caption = "simulated bench, ideal";
  std::string error;
  const auto files = drawSweepPlots(input, dir, error);
  ASSERT_EQ(error, "");
  ASSERT_EQ(files.size(), 4U);
  for (const char* name : {"sweep_radius.png", "sweep_spin.png"}) {
    const std::string png = fileText(dir / name);
    ASSERT_GT(png.size(), 2000U) << name;
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << name;
  }
  for (const char* name : {"sweep_radius.svg", "sweep_spin.svg"}) {
    const std::string svg = fileText(dir / name);
    EXPECT_NE(svg.find("<svg"), std::string::npos) << name;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << name;
  }
  // PLplot's svg driver writes every character of a text as a numeric entity (&#x31;) inside
  // tspans, so look for the texts with the markup removed and the entities decoded (ASCII here).
  const auto textOf = [](const std::string& svg) {
    std::string plain;
    bool inTag = false;
    for (std::size_t i = 0; i < svg.size(); ++i) {
      const char c = svg[i];
      if (c == '<') inTag = true;
      if (!inTag) {
        if (svg.compare(i, 3, "&#x") == 0) {
          const std::size_t end = svg.find(';', i);
          plain += static_cast<char>(std::stoi(svg.substr(i + 3, end - i - 3), nullptr, 16));
          i = end;
        } else {
          plain += c;
        }
      }
      if (c == '>') inTag = false;
    }
    return plain;
  };
  const std::string radius = textOf(fileText(dir / "sweep_radius.svg"));
  EXPECT_NE(radius.find("contact circle radius"), std::string::npos);
  EXPECT_NE(radius.find("target spin rate (deg/s)"), std::string::npos);
  EXPECT_NE(radius.find("model (planned)"), std::string::npos);
  EXPECT_NE(radius.find("open loop"), std::string::npos);
  EXPECT_NE(radius.find("closed loop"), std::string::npos);
  EXPECT_NE(radius.find("simulated bench, ideal"), std::string::npos);

  input.rows.pop_back();  // no closed loop left
  ASSERT_EQ(drawSweepFigure(input, SweepFigure::kSpin, PlotFormat::kSvg, dir / "open.svg"), "");
  const std::string open = textOf(fileText(dir / "open.svg"));
  EXPECT_NE(open.find("open loop"), std::string::npos);
  EXPECT_EQ(open.find("closed loop"), std::string::npos);
  fs::remove_all(dir);
}

TEST(SweepPlot, NothingToPlotIsAnError) {
  const fs::path dir = freshDir("empty");
  EXPECT_NE(drawSweepFigure({}, SweepFigure::kRadius, PlotFormat::kPng, dir / "x.png"), "");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ballcloth::device
