// exostudio-cli measure and markers: demo photo and video written by `markers`, measured back
// by `measure` (text, JSON, CSV), the marker sheet, the manual fallback, and bad input.

#include <gtest/gtest.h>

#include <filesystem>

#include "cli_runner.hpp"
#include "exo/common/atomic_file.hpp"

namespace {
struct TempDir {
  std::string path;
  explicit TempDir(const std::string& name) : path(makeTempDir(name)) {}
  ~TempDir() { std::filesystem::remove_all(path); }
};
}  // namespace

TEST(CliMeasure, PhotoAnglesInJsonMatchTheDemoPhoto) {
  TempDir d("measure_photo");
  const std::string photo = d.path + "/side.png";
  ASSERT_EQ(runCli({"markers", "--demo-photo", photo, "--shoulder-deg", "75", "--elbow-deg", "40"})
                .exit_code,
            0);
  const CliResult r = runCli({"measure", photo, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["command"], "measure");
  EXPECT_EQ(j["kind"], "photo");
  EXPECT_EQ(j["inputs"]["dictionary"], "DICT_4X4_50");
  EXPECT_EQ(j["inputs"]["ids"]["upper_arm"], 1);
  EXPECT_NEAR(j["shoulder_deg"].get<double>(), 75.0, 1.0);  // clean image: within 1 deg
  EXPECT_NEAR(j["elbow_deg"].get<double>(), 40.0, 1.0);
  EXPECT_TRUE(j["missing"].empty());
  EXPECT_EQ(j["markers"].size(), 3u);
  const CliResult t = runCli({"measure", photo});
  EXPECT_NE(t.out.find("Shoulder flexion: "), std::string::npos) << t.out;
}

TEST(CliMeasure, LeftFacingPhotoNeedsFacingLeft) {
  TempDir d("measure_left");
  const std::string photo = d.path + "/left.png";
  ASSERT_EQ(runCli({"markers", "--demo-photo", photo, "--facing", "left", "--shoulder-deg", "120",
                    "--elbow-deg", "20"})
                .exit_code,
            0);
  const auto j = runCli({"measure", photo, "--facing", "left", "--json"}).json();
  EXPECT_NEAR(j["shoulder_deg"].get<double>(), 120.0, 1.0);
  EXPECT_NEAR(j["elbow_deg"].get<double>(), 20.0, 1.0);
  const auto wrong = runCli({"measure", photo, "--json"}).json();  // mirrored reading
  EXPECT_NEAR(wrong["shoulder_deg"].get<double>(), 240.0, 1.0);
}

TEST(CliMeasure, VideoGivesTrajectoryRomTaskAngleAndACsvForThePreview) {
  TempDir d("measure_video");
  const std::string video = d.path + "/motion.avi", csv = d.path + "/arm.csv";
  const CliResult w = runCli({"markers", "--demo-video", video, "--max-deg", "150", "--task-deg",
                              "100", "--fps", "20", "--json"});
  ASSERT_EQ(w.exit_code, 0) << w.err;
  EXPECT_NEAR(w.json()["demo_video"]["task_deg"].get<double>(), 100.0, 1e-9);
  const CliResult r = runCli({"measure", video, "--json", "--csv", csv});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["kind"], "video");
  EXPECT_DOUBLE_EQ(j["fps"].get<double>(), 20.0);
  EXPECT_EQ(j["frame_count"], 121);  // 6 s at 20 fps, both ends
  EXPECT_EQ(j["frames_measured"], 121);
  EXPECT_NEAR(j["rom"]["shoulder_max_deg"].get<double>(), 150.0, 1.0);
  ASSERT_TRUE(j["task"].is_object());
  EXPECT_NEAR(j["task"]["angle_deg"].get<double>(), 100.0, 1.0);
  EXPECT_DOUBLE_EQ(j["task"]["window_start_s"].get<double>(), 3.0);
  EXPECT_EQ(j["trajectory"]["time_s"].size(), 121u);
  EXPECT_DOUBLE_EQ(j["trajectory"]["time_s"][40].get<double>(), 2.0);  // frame / fps
  const std::string text = exo::readFile(csv);
  EXPECT_EQ(text.rfind("time_s,shoulder_deg,elbow_deg\n", 0), 0u);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 121);
  // --fps overrides the file's rate: times scale, angles do not.
  const auto slow = runCli({"measure", video, "--fps", "10", "--json"}).json();
  EXPECT_DOUBLE_EQ(slow["trajectory"]["time_s"][40].get<double>(), 4.0);
  // At half the rate a 1 s window holds half as much motion: frames 50-59 (the first half
  // second of the hold) now form a window of their own and qualify.
  EXPECT_DOUBLE_EQ(slow["task"]["window_start_s"].get<double>(), 5.0);
  const CliResult t = runCli({"measure", video});
  EXPECT_NE(t.out.find("Range of motion (maximum shoulder flexion): "), std::string::npos);
  EXPECT_NE(t.out.find("Task angle (first 1 s window held within 10 deg, from 3.00 s): "),
            std::string::npos)
      << t.out;
}

TEST(CliMeasure, ThreePointFallback) {
  TempDir d("measure_points");
  const std::string photo = d.path + "/p.png";
  ASSERT_EQ(runCli({"markers", "--demo-photo", photo}).exit_code, 0);
  // hip (640, 800), shoulder (640, 400), elbow straight forward (880, 400): 90 deg.
  const CliResult r = runCli({"measure", photo, "--points", "640,800,640,400,880,400", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(r.json()["shoulder_deg"].get<double>(), 90.0, 1e-9);
  EXPECT_NEAR(r.json()["vertex_angle_deg"].get<double>(), 90.0, 1e-9);
  const CliResult e =
      runCli({"measure", photo, "--points", "0,0,100,0,100,100", "--joint", "elbow", "--json"});
  EXPECT_NEAR(e.json()["elbow_deg"].get<double>(), -90.0,
              1e-9);  // forearm turned backward (facing right)
  const CliResult out = runCli({"measure", photo, "--points", "0,0,5000,0,1,1"});
  EXPECT_EQ(out.exit_code, 2);
  EXPECT_NE(out.err.find("Point 2 x (points) = 5000 px is not accepted"), std::string::npos)
      << out.err;
  EXPECT_EQ(runCli({"measure", photo, "--points", "1,2,3"}).exit_code, 2);
  EXPECT_EQ(runCli({"measure", photo, "--points", "5,5,5,5,9,9"}).exit_code, 2);
}

TEST(CliMeasure, ErrorsNameWhatIsWrong) {
  TempDir d("measure_errors");
  const std::string junk = d.path + "/junk.png";
  exo::writeFileAtomic(junk, "this is not a picture");
  const CliResult a = runCli({"measure", junk});
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_NE(a.err.find("is neither an image nor a video"), std::string::npos) << a.err;
  EXPECT_TRUE(a.out.empty());
  const CliResult b = runCli({"measure", d.path + "/none.png"});
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_NE(b.err.find("does not exist"), std::string::npos) << b.err;
  const std::string photo = d.path + "/p.png";
  ASSERT_EQ(runCli({"markers", "--demo-photo", photo}).exit_code, 0);
  const CliResult c = runCli({"measure", photo, "--dict", "DICT_5X5_100"});  // wrong dictionary
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_NE(c.err.find("no angle can be measured"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("DICT_4X4_50"), std::string::npos) << c.err;               // the hint
  const CliResult m = runCli({"measure", photo, "--forearm-id", "7", "--json"});  // one missing
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_TRUE(m.json()["elbow_deg"].is_null());
  EXPECT_EQ(m.json()["missing"][0], "forearm");
  EXPECT_NE(m.err.find("warning: forearm marker (DICT_4X4_50 id 7) not found"), std::string::npos)
      << m.err;
  for (const auto& args :
       std::vector<std::vector<std::string>>{{"measure", photo, "--dict", "DICT_9X9"},
                                             {"measure", photo, "--trunk-id", "1"},
                                             {"measure", photo, "--upper-arm-id", "99"},
                                             {"measure", photo, "--facing", "up"},
                                             {"measure", photo, "--fps", "-1"},
                                             {"measure"}}) {
    const CliResult r = runCli(args);
    EXPECT_EQ(r.exit_code, 2) << args.back() << r.err;
    EXPECT_NE(r.err.find("error: "), std::string::npos);
  }
}

TEST(CliMarkers, SheetAsPdfAndPng) {
  TempDir d("markers_sheet");
  const CliResult r =
      runCli({"markers", "-o", d.path + "/s.pdf", "--size-mm", "60", "--ids", "3,4", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["sheet"]["marker_size_mm"], 60.0);
  EXPECT_EQ(j["sheet"]["markers"].size(), 2u);
  EXPECT_EQ(j["sheet"]["markers"][0]["id"], 3);
  EXPECT_EQ(exo::readFile(d.path + "/s.pdf").rfind("%PDF-", 0), 0u);
  EXPECT_EQ(j["sheet"]["page"], "A4");
  const CliResult p = runCli({"markers", "-o", d.path + "/s.png"});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NE(p.out.find("Wrote 3 DICT_4X4_50 markers of 50 mm"), std::string::npos) << p.out;
  EXPECT_EQ(exo::readFile(d.path + "/s.png").rfind("\x89PNG", 0), 0u);
  // Letter, as SVG (Qt's SVG generator, the same drawing; issue 10).
  const CliResult l = runCli({"markers", "-o", d.path + "/s.svg", "--page", "Letter", "--json"});
  ASSERT_EQ(l.exit_code, 0) << l.err;
  EXPECT_EQ(l.json()["sheet"]["page"], "Letter");
  EXPECT_NEAR(l.json()["sheet"]["page_width_mm"].get<double>(), 215.9, 1e-9);
  EXPECT_NE(exo::readFile(d.path + "/s.svg").find("width=\"215.9mm\" height=\"279.4mm\""),
            std::string::npos);
  const CliResult a5 = runCli({"markers", "-o", d.path + "/s.pdf", "--page", "a5"});
  EXPECT_EQ(a5.exit_code, 2);
  EXPECT_NE(a5.err.find("\"a5\" is not accepted: expected \"a4\" or \"letter\""), std::string::npos)
      << a5.err;
  EXPECT_EQ(runCli({"markers"}).exit_code, 2);
  const CliResult txt = runCli({"markers", "-o", d.path + "/s.txt"});
  EXPECT_EQ(txt.exit_code, 2);
  EXPECT_NE(txt.err.find("expected a name ending in .pdf, .svg or .png"), std::string::npos)
      << txt.err;
  EXPECT_EQ(runCli({"markers", "-o", d.path + "/s.pdf", "--size-mm", "500"}).exit_code, 2);
  EXPECT_EQ(runCli({"markers", "-o", d.path + "/s.pdf", "--ids", "0,1,2,3,4,5,6,7,8,9,10,11,12"})
                .exit_code,
            2);
  EXPECT_EQ(runCli({"markers", "-o", d.path + "/no/such/dir/s.pdf"}).exit_code, 1);
  const CliResult h = runCli({"markers", "--help"});
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("--size-mm"), std::string::npos);
}
