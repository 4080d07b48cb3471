// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/document/autosave_recovery.hpp"

#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>

#include "app/gui/main_window.hpp"

namespace posturelab::gui {

AutosaveRecovery::AutosaveRecovery(MainWindow* window) : QObject(window), window_(window) {}

bool AutosaveRecovery::offer(const QString& folder) {
  orphans_ = claimOrphanedAutosaves(folder);
  if (orphans_.empty()) return false;
  const AutosaveRecord& newest = orphans_.front().record;
  const QString name = !newest.originalFile.isEmpty() ? QFileInfo(newest.originalFile).fileName()
                       : !newest.sceneName.isEmpty() ? newest.sceneName
                                                     : tr("Untitled");
  box_ = new QMessageBox(QMessageBox::Question, tr("Recover unsaved changes"),
                         tr("PostureLab did not end cleanly and kept unsaved changes to %1 (autosaved %2).")
                             .arg(name, newest.saved.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"))),
                         QMessageBox::NoButton, window_);
  box_->setObjectName(QStringLiteral("autosaveRecoveryBox"));
  if (orphans_.size() > 1)
    box_->setInformativeText(tr("%n more autosaved scene(s) will be offered at the next start.", nullptr,
                                static_cast<int>(orphans_.size() - 1)));
  QPushButton* recover = box_->addButton(tr("&Recover"), QMessageBox::AcceptRole);
  recover->setObjectName(QStringLiteral("recoverButton"));
  box_->addButton(tr("&Discard"), QMessageBox::DestructiveRole)->setObjectName(QStringLiteral("discardButton"));
  box_->addButton(tr("&Later"), QMessageBox::RejectRole)->setObjectName(QStringLiteral("laterButton"));
  box_->setDefaultButton(recover);
  box_->setAttribute(Qt::WA_DeleteOnClose);
  connect(box_, &QMessageBox::buttonClicked, this, [this](QAbstractButton* button) {
    const QString id = button->objectName();
    choose(id == QLatin1String("recoverButton")   ? RecoveryChoice::Recover
           : id == QLatin1String("discardButton") ? RecoveryChoice::Discard
                                                  : RecoveryChoice::Later);
  });
  box_->setWindowModality(Qt::WindowModal);
  box_->open();
  return true;
}

void AutosaveRecovery::choose(RecoveryChoice choice) {
  if (orphans_.empty()) return;
  if (choice == RecoveryChoice::Recover) {
    OrphanedAutosave& newest = orphans_.front();
    const auto scene = readAutosavedScene(*newest.store);
    if (scene) {
      window_->recoverScene(*scene, newest.record.originalFile);
      newest.store->end();  // now in this session's autosave
    } else {
      auto* error = new QMessageBox(QMessageBox::Warning, tr("Cannot recover"),
                                    tr("The autosaved scene could not be read; it is kept."), QMessageBox::Ok, window_);
      error->setInformativeText(QString::fromStdString(scene.error()));
      error->setAttribute(Qt::WA_DeleteOnClose);
      error->open();
    }
  } else if (choice == RecoveryChoice::Discard) {
    for (OrphanedAutosave& orphan : orphans_) orphan.store->end();
  }
  orphans_.clear();  // the rest are released (their locks) and kept for later
  emit chosen(choice);
}

bool offerAutosaveRecovery(MainWindow& window) { return (new AutosaveRecovery(&window))->offer(); }

}  // namespace posturelab::gui
