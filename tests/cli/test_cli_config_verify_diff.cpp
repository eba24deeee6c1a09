// exostudio-cli verify and diff on files made by export.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "cli_runner.hpp"
#include "exo/common/atomic_file.hpp"

namespace {
struct ConfigFiles {
  std::string base, keys, a, b;
};
ConfigFiles makeFiles(const std::string& name) {
  ConfigFiles s;
  s.base = makeTempDir(name);
  s.keys = s.base + "/keys";
  EXPECT_EQ(runCli({"keygen", "--dir", s.keys}).exit_code, 0);
  s.a = s.base + "/a.json";
  s.b = s.base + "/b.json";
  EXPECT_EQ(runCli({"export", "--height", "1.75", "--weight", "85", "--task-deg", "120",
                    "--key-dir", s.keys, "-o", s.a, "--set", "controller.kp_A_per_rad=1"})
                .exit_code,
            0);
  EXPECT_EQ(runCli({"export", "--height", "1.75", "--weight", "85", "--task-deg", "110",
                    "--key-dir", s.keys, "-o", s.b, "--set", "controller.kp_A_per_rad=1.5"})
                .exit_code,
            0);
  return s;
}
}  // namespace

TEST(CliVerify, AcceptsAGoodFileAndNamesTheCheckThatFails) {
  const ConfigFiles s = makeFiles("verify");
  const std::string pub = s.keys + "/device-signing.pub";
  const CliResult ok = runCli({"verify", s.a, "--pubkey", pub, "--json"});
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ok.json()["valid"], true);
  EXPECT_EQ(ok.json()["status"], "ok");
  EXPECT_EQ(ok.json()["signature_verified"], true);

  std::string text = exo::readFile(s.a);
  text.replace(text.find("\"mass_kg\": 85"), 13, "\"mass_kg\": 95");
  exo::writeFileAtomic(s.base + "/tampered.json", text);
  const CliResult bad = runCli({"verify", s.base + "/tampered.json", "--pubkey", pub, "--json"});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(bad.json()["status"], "checksum_mismatch");
  EXPECT_EQ(bad.json()["device_check_exit_code"], 7);
  EXPECT_NE(bad.err.find("checksum mismatch"), std::string::npos);

  const CliResult fw = runCli({"verify", s.a, "--pubkey", pub, "--firmware", "3.0.0"});
  EXPECT_EQ(fw.exit_code, 1);
  EXPECT_NE(fw.err.find("firmware_incompatible"), std::string::npos);

  ::setenv("XDG_CONFIG_HOME", (s.base + "/empty").c_str(), 1);
  const CliResult nokey = runCli({"verify", s.a});
  ::unsetenv("XDG_CONFIG_HOME");
  EXPECT_EQ(nokey.exit_code, 2);
  EXPECT_NE(nokey.err.find("no --pubkey given"), std::string::npos);
  std::filesystem::remove_all(s.base);
}

TEST(CliDiff, ListsChangedValuesWithUnitsAndSpotsASignatureOnlyChange) {
  const ConfigFiles s = makeFiles("diff");
  const CliResult d = runCli({"diff", s.a, s.b, "--json"});
  ASSERT_EQ(d.exit_code, 0) << d.err;
  const auto j = d.json();
  EXPECT_FALSE(j["same_meaning"].get<bool>());
  bool saw_kp = false, saw_beta = false;
  for (const auto& c : j["changes"]) {
    if (c["path"] == "controller.kp_A_per_rad") {
      saw_kp = true;
      EXPECT_EQ(c["text"], "1 -> 1.5 A/rad (+0.5)");
      EXPECT_EQ(c["unit"], "A/rad");
    }
    if (c["path"] == "pata.beta_rad") {
      saw_beta = true;
      // beta solved on the motorised model: 2.85 deg for 120 deg, 12.69 deg for 110 deg.
      const std::string t = c["text"].get<std::string>();
      EXPECT_EQ(t.rfind("2.85", 0), 0u) << t;
      EXPECT_NE(t.find(" -> 12.69"), std::string::npos) << t;
      EXPECT_NE(t.find(" deg (+9.84"), std::string::npos) << t;
    }
  }
  EXPECT_TRUE(saw_kp);
  EXPECT_TRUE(saw_beta);
  const CliResult text = runCli({"diff", s.a, s.b});
  EXPECT_NE(text.out.find("controller.kp_A_per_rad: 1 -> 1.5 A/rad (+0.5)"), std::string::npos)
      << text.out;

  // Same settings, new key pair: only the signature changes.
  const std::string keys2 = s.base + "/keys2";
  ASSERT_EQ(runCli({"keygen", "--dir", keys2}).exit_code, 0);
  const std::string c = s.base + "/c.json";
  ASSERT_EQ(runCli({"export", "--height", "1.75", "--weight", "85", "--task-deg", "120",
                    "--key-dir", keys2, "-o", c, "--set", "controller.kp_A_per_rad=1"})
                .exit_code,
            0);
  const CliResult sig = runCli({"diff", s.a, c, "--json"});
  ASSERT_EQ(sig.exit_code, 0) << sig.err;
  EXPECT_TRUE(sig.json()["signature_only"].get<bool>());
  EXPECT_EQ(sig.json()["changes"].size(), 0u);
  EXPECT_NE(runCli({"diff", s.a, c}).out.find("only the signature changed"), std::string::npos);
  EXPECT_EQ(runCli({"diff", s.a, s.base + "/missing.json"}).exit_code, 2);
  std::filesystem::remove_all(s.base);
}

TEST(CliVerify, AMissingPublicKeyOrAMalformedFirmwareIsBadInput) {  // #9: exit 2 as documented
  const ConfigFiles s = makeFiles("verify_bad_input");
  const CliResult missing = runCli({"verify", s.a, "--pubkey", s.base + "/MISSING"});
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  EXPECT_NE(missing.err.find("MISSING"), std::string::npos) << missing.err;
  const CliResult dir = runCli({"verify", s.a, "--pubkey", s.keys});
  EXPECT_EQ(dir.exit_code, 2) << dir.err;
  EXPECT_NE(dir.err.find("Is a directory"), std::string::npos) << dir.err;
  const std::string pub = s.keys + "/device-signing.pub";
  const CliResult fw = runCli({"verify", s.a, "--pubkey", pub, "--firmware", "1.0.0-rc1"});
  EXPECT_EQ(fw.exit_code, 2) << fw.err;
  EXPECT_NE(fw.err.find("pre-release and build tags"), std::string::npos) << fw.err;
  std::filesystem::remove_all(s.base);
}

TEST(CliDiff, NamesWhichFileCannotBeComparedAndADirectoryAsOne) {  // #9
  const ConfigFiles s = makeFiles("diff_bad_input");
  const CliResult b_missing = runCli({"diff", s.a, s.base + "/missing.json"});
  EXPECT_EQ(b_missing.exit_code, 2);
  EXPECT_NE(b_missing.err.find("cannot compare: file B '" + s.base + "/missing.json'"),
            std::string::npos)
      << b_missing.err;
  const CliResult a_dir = runCli({"diff", s.keys, s.b});
  EXPECT_EQ(a_dir.exit_code, 2);
  EXPECT_NE(a_dir.err.find("cannot compare: file A '" + s.keys + "'"), std::string::npos)
      << a_dir.err;
  EXPECT_NE(a_dir.err.find("it is a directory, not a device file"), std::string::npos) << a_dir.err;
  exo::writeFileAtomic(s.base + "/junk.json", "{not json");
  const CliResult b_junk = runCli({"diff", s.a, s.base + "/junk.json"});
  EXPECT_EQ(b_junk.exit_code, 2);
  EXPECT_NE(b_junk.err.find("file B"), std::string::npos) << b_junk.err;
  EXPECT_NE(b_junk.err.find("malformed"), std::string::npos) << b_junk.err;
  std::filesystem::remove_all(s.base);
}
