// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/document/autosaver.hpp"

#include <QSettings>
#include <QUuid>

#include <algorithm>

#include "app/gui/document/scene_document.hpp"

namespace posturelab::gui {

Autosaver::Autosaver(SceneDocument* document, QObject* parent)
    : QObject(parent),
      document_(document),
      store_(autosaveFolder(), QUuid::createUuid().toString(QUuid::WithoutBraces)) {
  bool ok = false;
  const int seconds = QSettings().value(QStringLiteral("autosave/intervalSeconds"), kDefaultAutosaveSeconds).toInt(&ok);
  intervalSeconds_ = ok ? std::clamp(seconds, 0, 24 * 3600) : kDefaultAutosaveSeconds;
  connect(document_, &SceneDocument::sceneChanged, this, [this] { changed_ = true; });
  connect(document_, &SceneDocument::modifiedChanged, this, [this](bool modified) {
    if (modified) {
      changed_ = true;
    } else if (written_) {
      store_.removeFiles();  // saved or back to the saved state: nothing to recover
      written_ = false;
    }
  });
  connect(&timer_, &QTimer::timeout, this, [this] {
    if (changed_) saveNow();
  });
  if (intervalSeconds_ > 0) timer_.start(intervalSeconds_ * 1000);
}

Autosaver::~Autosaver() { endSession(); }

bool Autosaver::saveNow() {
  if (ended_ || !document_->isModified()) return true;
  changed_ = false;
  if (auto written = store_.write(document_->file(), document_->filePath()); !written) {
    emit message(tr("Autosave failed: %1").arg(QString::fromStdString(written.error())));
    return false;
  }
  written_ = true;
  return true;
}

void Autosaver::endSession() {
  if (ended_) return;
  ended_ = true;
  timer_.stop();
  store_.end();
}

}  // namespace posturelab::gui
