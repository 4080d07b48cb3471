#pragma once
/// @file
/// The workbench's main window: workspace view in the centre, docks around it.

#include <QMainWindow>
#include <QString>

namespace posturelab::gui {

/// The PostureLab main window.
class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
};

}  // namespace posturelab::gui
