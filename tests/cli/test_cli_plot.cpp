// exostudio-cli --plot (issue 10): the studio's plots drawn headless into SVG, PNG and PDF, read
// back with each format's reader, and the curve CSV's assist_fraction column against --json.

#include <gtest/gtest.h>

#include <QString>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "cli_runner.hpp"
#include "plot_files.hpp"

namespace fs = std::filesystem;
using plot_files::closeRel;

namespace {
const std::vector<std::string> kCurve = {
    "curve", "--preset", "pulley_hit_pose", "--height", "1.75", "--weight", "70"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// No display at all, and a platform that would need one: the CLI must choose offscreen itself.
class CliPlot : public ::testing::Test {
 protected:
  void SetUp() override {
    ::unsetenv("DISPLAY");
    ::unsetenv("WAYLAND_DISPLAY");
    ::setenv("QT_QPA_PLATFORM", "xcb", 1);
  }
};
}  // namespace

// The CSV had no assist fraction; --json had it (null where undefined). Every column now equals
// --json's numbers within 1e-9 relative (the CSV writes the shortest exact form, so they agree
// to the last bit in practice), null as an empty cell.
TEST_F(CliPlot, CurveCsvCarriesTheAssistFractionOfTheJson) {
  const std::string d = makeTempDir("plot-csv");
  const CliResult r = runCli(with(kCurve, {"--json", "--csv", d + "/c.csv", "--step-deg", "0.5"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = r.json()["curve"];
  const plot_files::Csv csv = plot_files::readCsv(d + "/c.csv");
  const std::vector<std::string> want = {"angle_deg", "torque_Nm", "energy_J", "load_Nm",
                                         "assist_fraction"};
  ASSERT_EQ(csv.header, want);
  std::size_t nulls = 0;
  for (std::size_t c = 0; c < want.size(); ++c) {
    const auto& col = j[want[c]];
    ASSERT_EQ(csv.columns[c].size(), col.size()) << want[c];
    ASSERT_EQ(col.size(), 361u);
    for (std::size_t i = 0; i < col.size(); ++i) {
      if (col[i].is_null()) {
        ++nulls;
        EXPECT_TRUE(std::isnan(csv.columns[c][i])) << want[c] << " row " << i;
        continue;
      }
      EXPECT_TRUE(closeRel(csv.columns[c][i], col[i].get<double>()))
          << want[c] << " row " << i << ": " << csv.columns[c][i] << " vs " << col[i];
    }
  }
  EXPECT_GT(nulls, 0u);  // near 0 and 180 deg the fraction is undefined: empty cells
  // Without a wearer there is no load and no fraction.
  const CliResult bare = runCli({"curve", "--preset", "pulley_hit_pose", "--csv", d + "/b.csv"});
  ASSERT_EQ(bare.exit_code, 0) << bare.err;
  EXPECT_EQ(plot_files::readCsv(d + "/b.csv").header,
            (std::vector<std::string>{"angle_deg", "torque_Nm", "energy_J"}));
}

TEST_F(CliPlot, CurvePlotOpensInEachFormatAtTheSizeAsked) {
  const std::string d = makeTempDir("plot-curve");
  const CliResult png = runCli(
      with(kCurve, {"--plot", d + "/t.png", "--plot-width", "1200", "--plot-height", "700"}));
  ASSERT_EQ(png.exit_code, 0) << png.err;
  EXPECT_NE(png.out.find("Wrote the plot (1200 x 700 px) to " + d + "/t.png"), std::string::npos)
      << png.out;
  EXPECT_EQ(plot_files::pngSize(QString::fromStdString(d + "/t.png")), QSize(1200, 700));
  const CliResult svg = runCli(with(kCurve, {"--plot", d + "/t.svg"}));
  ASSERT_EQ(svg.exit_code, 0) << svg.err;
  // The load and the assist are drawn on the studio's 0.5 deg grid: 361 points each.
  const plot_files::SvgShapes shapes = plot_files::readSvg(QString::fromStdString(d + "/t.svg"));
  ASSERT_TRUE(shapes.parsed);
  EXPECT_GE(shapes.longest, 300) << "no curve of the 361 grid points";
  EXPECT_LE(shapes.longest, 2000);
  const CliResult pdf = runCli(with(kCurve, {"--plot", d + "/t.pdf"}));
  ASSERT_EQ(pdf.exit_code, 0) << pdf.err;
  const int pages = plot_files::pdfPages(QString::fromStdString(d + "/t.pdf"));
  if (pages < 0) GTEST_SKIP() << "pdfinfo (poppler-utils) is not installed";
  EXPECT_EQ(pages, 1);
}

TEST_F(CliPlot, EveryViewCommandDrawsItsPlot) {
  const std::string d = makeTempDir("plot-all");
  struct Case {
    std::vector<std::string> args;
    int min_points;  // in paths and polylines: the curves' samples (or 0)
    int min_rects;   // the population map's cells
  };
  const std::vector<Case> cases = {
      {{"load", "--height", "1.75", "--weight", "70"}, 361, 0},  // the studio's 0.5 deg grid
      {{"rom"}, 181, 0},                                         // 1 deg over -90..90
      {{"population", "--preset", "pulley_hit_pose"}, 0, 2 * 11 * 16},
      {{"preview", "--height", "1.75", "--weight", "70"}, 1000, 0},
  };
  for (const auto& [c, min_points, min_rects] : cases) {
    const std::string file = d + "/" + c[0] + ".png";
    const CliResult r = runCli(with(c, {"--plot", file}));
    ASSERT_EQ(r.exit_code, 0) << c[0] << ": " << r.err;
    EXPECT_EQ(plot_files::pngSize(QString::fromStdString(file)), QSize(1600, 1000)) << c[0];
    const std::string svg = d + "/" + c[0] + ".svg";
    ASSERT_EQ(runCli(with(c, {"--plot", svg})).exit_code, 0) << c[0];
    const plot_files::SvgShapes shapes = plot_files::readSvg(QString::fromStdString(svg));
    EXPECT_TRUE(shapes.parsed) << c[0];
    EXPECT_GE(shapes.total, min_points) << c[0];
    EXPECT_GE(shapes.rects, min_rects) << c[0];
  }
}

TEST_F(CliPlot, ABadPlotFileIsRefusedBeforeAnythingIsWritten) {
  const std::string d = makeTempDir("plot-bad");
  const CliResult txt = runCli(with(kCurve, {"--plot", d + "/t.txt", "--csv", d + "/c.csv"}));
  EXPECT_EQ(txt.exit_code, 2);
  EXPECT_NE(txt.err.find("--plot '" + d + "/t.txt' is not accepted"), std::string::npos) << txt.err;
  EXPECT_NE(txt.err.find(".svg, .png or .pdf"), std::string::npos) << txt.err;
  EXPECT_FALSE(fs::exists(d + "/t.txt"));
  EXPECT_FALSE(fs::exists(d + "/c.csv"));
  EXPECT_EQ(runCli(with(kCurve, {"--plot", "-"})).exit_code, 2);
  const CliResult same = runCli(with(kCurve, {"--csv", d + "/x.svg", "--plot", d + "/x.svg"}));
  EXPECT_EQ(same.exit_code, 2);
  EXPECT_NE(same.err.find("--csv and --plot name the same file"), std::string::npos) << same.err;
  const CliResult dir = runCli(with(kCurve, {"--plot", d}));
  EXPECT_EQ(dir.exit_code, 2);
  fs::create_directory(d + "/dir.png");
  const CliResult dpng = runCli(with(kCurve, {"--plot", d + "/dir.png"}));
  EXPECT_EQ(dpng.exit_code, 2);
  EXPECT_NE(dpng.err.find("dir.png' is a directory"), std::string::npos) << dpng.err;
  const CliResult size = runCli(with(kCurve, {"--plot", d + "/s.png", "--plot-width", "50"}));
  EXPECT_EQ(size.exit_code, 2);
  EXPECT_NE(size.err.find("--plot-width"), std::string::npos) << size.err;
  const CliResult nowearer =
      runCli({"curve", "--preset", "pulley_hit_pose", "--plot", d + "/n.png"});
  EXPECT_EQ(nowearer.exit_code, 2);
  EXPECT_NE(nowearer.err.find("--height and --weight"), std::string::npos) << nowearer.err;
}
