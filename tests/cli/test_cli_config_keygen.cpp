// exostudio-cli keygen: the studio's key pair, mode 0600, no silent overwrite.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>

#include "cli_runner.hpp"

TEST(CliKeygen, WritesTheKeyPairAndRefusesToOverwriteWithoutForce) {
  const std::string dir = makeTempDir("keygen") + "/keys";
  const CliResult r = runCli({"keygen", "--dir", dir, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = r.json();
  EXPECT_EQ(j["command"], "keygen");
  EXPECT_EQ(j["secret_key_path"], dir + "/device-signing.key");
  EXPECT_EQ(j["public_key_path"], dir + "/device-signing.pub");
  EXPECT_EQ(j["key_id"].get<std::string>().size(), 16u);
  struct stat st {};
  ASSERT_EQ(::stat((dir + "/device-signing.key").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);

  const CliResult again = runCli({"keygen", "--dir", dir});
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("refusing to overwrite"), std::string::npos) << again.err;

  const CliResult forced = runCli({"keygen", "--dir", dir, "--force", "--json"});
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(forced.json()["key_id"], j["key_id"]);
  std::filesystem::remove_all(std::filesystem::path(dir).parent_path());
}

TEST(CliKeygen, DefaultDirectoryIsUnderXdgConfigHome) {
  const std::string xdg = makeTempDir("keygen_xdg");
  ::setenv("XDG_CONFIG_HOME", xdg.c_str(), 1);  // inherited by the child process
  const CliResult r = runCli({"keygen"});
  ::unsetenv("XDG_CONFIG_HOME");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(xdg + "/exostudio/device-signing.key"));
  EXPECT_NE(r.out.find("install it on the device"), std::string::npos);
  std::filesystem::remove_all(xdg);
}
