#include "widgets/properties_panel.hpp"

#include <QVBoxLayout>

namespace posturelab::widgets {

struct PropertiesPanel::Impl {};

PropertiesPanel::PropertiesPanel(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  new QVBoxLayout(this);
}

PropertiesPanel::~PropertiesPanel() = default;

void PropertiesPanel::setValues(const PropertiesValues& values) { values_ = values; }
void PropertiesPanel::setSpectralRadius(std::optional<double>) {}
void PropertiesPanel::setObstacle(int, const Obstacle&) {}
void PropertiesPanel::clearObstacle() {}
void PropertiesPanel::setWaypoint(int, const Posture&) {}
void PropertiesPanel::clearWaypoint() {}
QWidget* PropertiesPanel::editorFor(const QString&) const { return nullptr; }

}  // namespace posturelab::widgets
