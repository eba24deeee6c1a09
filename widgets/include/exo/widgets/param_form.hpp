#pragma once
// A form of editors generated from a list of parameter metadata: one labelled ParamEditor per
// ParamMeta, values read and written as one SI vector in the metadata's order. The mechanism
// panels are this form over Mechanism::params(). With sliders, each editor has a slider under
// it over the same range in the metadata's steps: dragging it changes the value live, and the
// form says when a drag starts and ends so that the document makes one undo step of it
// (docs/decisions.md D-LIVE-1).

#include <QWidget>
#include <vector>

#include "exo/common/param.hpp"

class QSlider;

namespace exo::widgets {

class ParamEditor;

class ParamForm : public QWidget {
  Q_OBJECT
 public:
  enum class Sliders { None, Under };
  explicit ParamForm(std::vector<ParamMeta> metas, QWidget* parent = nullptr,
                     Sliders sliders = Sliders::None);

  const std::vector<ParamMeta>& metas() const { return metas_; }
  /// Values in SI, in metadata order.
  std::vector<double> values() const;
  /// Shows `values_si` (metadata order) without emitting changed().
  void setValues(const std::vector<double>& values_si);
  /// The editor of `key`, or nullptr.
  ParamEditor* editor(const std::string& key) const;
  /// The slider of `key`, or nullptr (a form without sliders).
  QSlider* slider(const std::string& key) const;
  /// Gives this form's labels at least the width of `other`'s widest, so that two forms stacked
  /// in one box line their fields up.
  void alignLabelsWith(const ParamForm& other);

 signals:
  /// Emitted once per real change of any value; `index` is the parameter that changed.
  void changed(int index);
  /// The user pressed (started) and released (finished) the slider of parameter `index`.
  void dragStarted(int index);
  void dragFinished(int index);

 private:
  QSlider* makeSlider(std::size_t index);
  void showOnSlider(std::size_t index);

  std::vector<ParamMeta> metas_;
  std::vector<ParamEditor*> editors_;
  std::vector<QSlider*> sliders_;  ///< empty without sliders
};

}  // namespace exo::widgets
