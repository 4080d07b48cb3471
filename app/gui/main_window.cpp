#include "app/gui/main_window.hpp"

#include <QLabel>
#include <QStatusBar>

namespace posturelab::gui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName("MainWindow");
  setWindowTitle(tr("PostureLab"));
  auto* placeholder = new QLabel(tr("PostureLab"), this);
  placeholder->setAlignment(Qt::AlignCenter);
  setCentralWidget(placeholder);
  statusBar()->showMessage(tr("Ready"));
  resize(1280, 800);
}

}  // namespace posturelab::gui
