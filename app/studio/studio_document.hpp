#pragma once
// The studio's document: the one owner of what the user is designing (for now the wearer and
// the task's load case) and of the results derived from it. Panels edit it through setters;
// views listen to changed(). Results are recomputed once per real change.

#include <QObject>
#include <QString>
#include <vector>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/anthropometry/wearer.hpp"

namespace exo::studio {

/// Everything the views show about the wearer's load. When `error` is set the inputs were
/// rejected and the other fields hold the last valid result.
struct LoadResult {
  Wearer wearer;
  std::vector<double> theta_deg;  ///< 0-180 deg in 0.5 deg steps
  std::vector<double> torque_Nm;  ///< tau_load at each angle
  LoadPeak peak;
  double target_torque_Nm = 0.0;  ///< 0.5 tau_load(90 deg), straight arm, no tool
  double inertia_kgm2 = 0.0;
  std::vector<std::string> warnings;
  QString error;
};

class StudioDocument : public QObject {
  Q_OBJECT
 public:
  explicit StudioDocument(QObject* parent = nullptr);

  const WearerSpec& wearer() const { return wearer_; }
  const LoadCase& loadCase() const { return load_; }
  const LoadResult& loadResult() const { return result_; }

  /// Changes wearer and load case together; emits changed() once if anything differs.
  void setWearerAndLoad(const WearerSpec& wearer, const LoadCase& load);

 signals:
  void changed();

 private:
  void recompute();

  WearerSpec wearer_;
  LoadCase load_;
  LoadResult result_;
};

}  // namespace exo::studio
