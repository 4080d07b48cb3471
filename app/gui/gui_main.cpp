#include <QApplication>

#include <iostream>

#include "app/gui/display_check.hpp"
#include "app/gui/main_window.hpp"

int main(int argc, char** argv) {
  if (const std::string message = posturelab::gui::missingDisplayMessage(argc, argv);
      !message.empty()) {
    std::cerr << message << "\n";
    return 1;
  }
  QApplication app(argc, argv);
  QApplication::setApplicationName("PostureLab");
  QApplication::setOrganizationName("PostureLab");
  posturelab::gui::MainWindow window;
  window.show();
  return QApplication::exec();
}
