// Issue 21: every registered torque generator, the built-in ones and a test-only fourth one
// (tests/support/exo/testing/test_generator, one folder and one registration), runs through
// every page's core computation: the document's results, who it fits, the drawing, the device
// file path and the fitting page. What does not apply to a generator is said, never a crash.

#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/asset_dir.hpp"
#include "exo/common/check.hpp"
#include "exo/fitting/fit.hpp"
#include "exo/project/device_export.hpp"
#include "exo/project/results.hpp"
#include "exo/testing/test_generator/test_generator.hpp"
#include "exo/torque/for_wearer.hpp"
#include "exo/torque/mechanism_drawing.hpp"
#include "exo/torque/mechanism_info.hpp"
#include "exo/torque/population.hpp"

using namespace exo;

namespace {
// The shipped preset of a built-in generator, or the test generator's own preset.
torque::Preset presetOf(const std::string& id) {
  if (id == exo::testing::kTestGeneratorId)
    return torque::parsePreset(exo::testing::testGeneratorPreset(), "test.json");
  const auto dirs = assetSearchPath(EXOSTUDIO_ASSET_DIR);
  for (const std::string& name : torque::listPresetNames(dirs)) {
    torque::Preset p = torque::findPreset(name, dirs);
    if (p.mechanism == id) return p;
  }
  throw std::runtime_error("no preset for " + id);
}
}  // namespace

TEST(EveryGenerator, TheRegistryHasTheFourAndRefusesDuplicates) {
  exo::testing::registerTestGenerator();
  exo::testing::registerTestGenerator();  // once only
  EXPECT_EQ(torque::mechanismIds(),
            (std::vector<std::string>{"spring_cam", "spring_cam_paper", "pulley", "motorised",
                                      exo::testing::kTestGeneratorId}));
  EXPECT_THROW(torque::registerMechanism(torque::mechanismInfo("pulley")), InputError);
  EXPECT_THROW(torque::mechanismInfo("nope"), InputError);
  EXPECT_EQ(torque::findMechanismInfo(""), nullptr);
}

TEST(EveryGenerator, EveryPageComputesOnEveryRegisteredGenerator) {
  exo::testing::registerTestGenerator();
  for (const torque::MechanismInfo& info : torque::registeredMechanisms()) {
    SCOPED_TRACE(info.id);
    const torque::Preset preset = presetOf(info.id);
    const auto mech = info.make();
    ASSERT_EQ(mech->id(), info.id);
    EXPECT_EQ(mech->findParamsProblem(preset.params), "");
    // The document's results: curve, metrics, sensitivities, load, assist at the PATA.
    const std::vector<torque::Preset> presets{preset};
    project::Results results(&presets);
    project::Project pr;
    pr.mechanism = project::ProjectMechanism{info.id, preset.name, {}};
    results.update(pr);
    EXPECT_EQ(results.mechanism().error, "");
    EXPECT_EQ(results.mechanism().torque_Nm.size(), results.mechanism().theta_rad.size());
    EXPECT_FALSE(results.mechanism().sensitivities.empty());
    EXPECT_EQ(results.mechanism().levels.empty(), !info.has_levels);
    EXPECT_TRUE(results.mechanism().metrics.peak.torque_Nm > 0.0);
    // Who it fits, on the project's load case.
    torque::PopulationGrid g;
    g.height_count = g.mass_count = 3;
    const torque::PopulationResult pop =
        torque::calcPopulation(*mech, results.mechanismValues(), g);
    EXPECT_EQ(pop.cells.size(), 2u * 3u * 3u);
    // The drawing: the mechanism, or a reason that says there is none.
    const torque::MechanismDrawing d =
        torque::buildMechanismDrawing(*mech, results.mechanismValues(), degToRad(90.0));
    EXPECT_EQ(d.valid(), info.drawing != torque::DrawingKind::None) << d.invalid_reason;
    if (!d.valid()) {
      EXPECT_NE(d.invalid_reason.find(info.id), std::string::npos);
    }
    // The wearer's keys are what setForWearer changes.
    const Wearer heavy = makeWearer({1.90, 110.0, Sex::Male, SegmentTableId::Winter2009});
    const torque::ParamValues set = torque::setForWearer(info.id, heavy, preset.params);
    for (std::size_t i = 0; i < set.size(); ++i) {
      const bool follows = std::find(info.wearer_keys.begin(), info.wearer_keys.end(),
                                     mech->params()[i].key) != info.wearer_keys.end();
      if (!follows) {
        EXPECT_EQ(set[i], preset.params[i]) << mech->params()[i].key;
      }
    }
    // The device file and the fitting page: a generator without a device says so by name.
    const auto kind = project::deviceKindForMechanism(info.id);
    fitting::FitRequest rq;
    if (kind) {
      EXPECT_NO_THROW(fitting::fitDevice(rq, preset));
    } else {
      try {
        fitting::fitDevice(rq, preset);
        ADD_FAILURE() << "fitted a generator that has no device";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(info.id), std::string::npos) << e.what();
      }
    }
  }
}

// The built-in generators each have their device kind and their 3D parts: a new built-in one
// without them fails here (the test-only one has neither, on purpose).
TEST(EveryGenerator, EveryBuiltInGeneratorHasADeviceAndSceneParts) {
  for (const std::string id : {"spring_cam", "spring_cam_paper", "pulley", "motorised"}) {
    const torque::MechanismInfo& info = torque::mechanismInfo(id);
    EXPECT_FALSE(info.scene.on_link.empty()) << id;
    EXPECT_FALSE(info.scene.cuff.empty()) << id;
    if (id != std::string("spring_cam_paper")) {  // a transcription kept for comparison
      EXPECT_TRUE(project::deviceKindForMechanism(id).has_value()) << id;
    }
  }
}
