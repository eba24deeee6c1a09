#include "studio_document.hpp"

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"

namespace exo::studio {

StudioDocument::StudioDocument(QObject* parent) : QObject(parent) { recompute(); }

void StudioDocument::setWearerAndLoad(const WearerSpec& wearer, const LoadCase& load) {
  if (wearer == wearer_ && load == load_) return;
  wearer_ = wearer;
  load_ = load;
  recompute();
  emit changed();
}

void StudioDocument::recompute() {
  try {
    LoadResult r;
    r.wearer = makeWearer(wearer_);
    const auto grid = makeAngleGrid(degToRad(0.5), kPi);
    r.torque_Nm = calcLoadCurve(r.wearer, load_, grid);
    r.theta_deg.reserve(grid.size());
    for (double t : grid) r.theta_deg.push_back(radToDeg(t));
    r.peak = calcLoadPeak(calcLoadMoments(r.wearer, load_));
    r.target_torque_Nm = calcTargetTorque(r.wearer);
    r.inertia_kgm2 = calcArmInertia(r.wearer, load_);
    r.warnings = checkFit(wearer_, fitRangeBowdenCable());
    result_ = std::move(r);
  } catch (const InputError& e) {
    result_.error = QString::fromStdString(e.what());
  }
}

}  // namespace exo::studio
