#pragma once
// The wearer panel: stature, body mass, sex and segment table of the wearer, and the task's
// posture and payload (elbow flexion, tool, an arm-borne device part). Numeric editors are
// generated from core metadata (wearerParams(), loadCaseParams()).

#include <QWidget>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/anthropometry/wearer.hpp"

class QCheckBox;
class QComboBox;
class QLabel;

namespace exo::widgets {

class ParamEditor;

class WearerPanel : public QWidget {
  Q_OBJECT
 public:
  explicit WearerPanel(QWidget* parent = nullptr);

  WearerSpec wearerSpec() const;
  LoadCase loadCase() const;
  /// Shows these values without emitting changed().
  void setValues(const WearerSpec& wearer, const LoadCase& load);
  /// A line under the form: a fit warning (amber) or an input error (red); empty hides it.
  void setMessage(const QString& text, bool is_error);

 signals:
  /// Emitted once per real change of any field.
  void changed();

 private:
  void emitIfChanged();

  ParamEditor* height_;
  ParamEditor* mass_;
  QComboBox* sex_;
  QComboBox* table_;
  ParamEditor* elbow_;
  ParamEditor* tool_mass_;
  QCheckBox* tool_at_hand_;
  ParamEditor* tool_distance_;
  ParamEditor* device_mass_;
  ParamEditor* device_distance_;
  QLabel* message_;
  WearerSpec last_wearer_;
  LoadCase last_load_;
};

}  // namespace exo::widgets
