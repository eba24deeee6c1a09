#pragma once
// A form of editors generated from a list of parameter metadata: one labelled ParamEditor per
// ParamMeta, values read and written as one SI vector in the metadata's order. The mechanism
// panels are this form over Mechanism::params().

#include <QWidget>
#include <vector>

#include "exo/common/param.hpp"

namespace exo::widgets {

class ParamEditor;

class ParamForm : public QWidget {
  Q_OBJECT
 public:
  explicit ParamForm(std::vector<ParamMeta> metas, QWidget* parent = nullptr);

  const std::vector<ParamMeta>& metas() const { return metas_; }
  /// Values in SI, in metadata order.
  std::vector<double> values() const;
  /// Shows `values_si` (metadata order) without emitting changed().
  void setValues(const std::vector<double>& values_si);
  /// The editor of `key`, or nullptr.
  ParamEditor* editor(const std::string& key) const;

 signals:
  /// Emitted once per real change of any value; `index` is the parameter that changed.
  void changed(int index);

 private:
  std::vector<ParamMeta> metas_;
  std::vector<ParamEditor*> editors_;
};

}  // namespace exo::widgets
