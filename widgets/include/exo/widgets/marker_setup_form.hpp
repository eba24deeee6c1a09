#pragma once
// Editors for which markers the measurement looks for, generated from core/imaging's marker
// setup (one source of truth): the dictionary from listMarkerDictionaries(), an id per segment
// (0 to the dictionary's size - 1), which way the wearer faces, and the printed marker size
// from markerSizeParam().

#include <QWidget>
#include <array>

#include "exo/imaging/marker_setup.hpp"

class QComboBox;
class QSpinBox;

namespace exo::widgets {

class ParamEditor;

class MarkerSetupForm : public QWidget {
  Q_OBJECT
 public:
  explicit MarkerSetupForm(QWidget* parent = nullptr);

  /// The setup as edited (not yet checked: the ids may repeat; see imaging::checkMarkerSetup).
  imaging::MarkerSetup setup() const;
  /// Shows `setup` without emitting changed(). The dictionary must be a known one.
  void setSetup(const imaging::MarkerSetup& setup);
  /// Printed marker size (m).
  double markerSizeM() const;

  QComboBox* dictionaryBox() const { return dict_; }
  QSpinBox* idBox(imaging::MarkedSegment s) const { return ids_[static_cast<std::size_t>(s)]; }
  QComboBox* facingBox() const { return facing_; }
  ParamEditor* sizeEditor() const { return size_; }

 signals:
  /// Emitted once per change of the dictionary, an id or the facing (not of the size, which
  /// only matters for the printed sheet).
  void changed();

 private:
  void onDictionaryChanged();

  QComboBox* dict_;
  std::array<QSpinBox*, imaging::kMarkedSegmentCount> ids_{};
  QComboBox* facing_;
  ParamEditor* size_;
  bool silent_ = false;
};

}  // namespace exo::widgets
