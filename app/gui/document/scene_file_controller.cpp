// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/document/scene_file_controller.hpp"

#include <QAction>
#include <QDir>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QIcon>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QUrl>

#include "app/gui/document/workbench_retime.hpp"
#include "app/gui/document/scene_document.hpp"
#include "app/gui/runners/simulation_runner.hpp"
#include "app/gui/scene_locations.hpp"
#include "posturelab/io/scene_json.hpp"
#include "widgets/atomic_save.hpp"

namespace posturelab::gui {

namespace {

/// Where File ▸ Open starts without a document: the installed (or source) example scenes; the
/// home folder when the only scenes are the embedded ones (":/…" is no folder for a dialog).
QString exampleScenesFolder() {
  const QString folder = scenesDirectory();
  return folder.startsWith(QLatin1Char(':')) ? QDir::homePath() : folder;
}

}  // namespace

SceneFileController::SceneFileController(SceneDocument* document, QMainWindow* window)
    : QObject(window),
      document_(document),
      window_(window),
      new_(new QAction(tr("&New"), this)),
      open_(new QAction(tr("&Open…"), this)),
      save_(new QAction(tr("&Save"), this)),
      saveAs_(new QAction(tr("Save &As…"), this)) {
  window_->setAcceptDrops(true);
  window_->installEventFilter(this);
  new_->setShortcut(QKeySequence::New);
  new_->setIcon(QIcon::fromTheme("document-new"));
  connect(new_, &QAction::triggered, this, &SceneFileController::newScene);
  open_->setShortcut(QKeySequence::Open);
  open_->setIcon(QIcon::fromTheme("document-open"));
  connect(open_, &QAction::triggered, this, &SceneFileController::openWithDialog);
  save_->setShortcut(QKeySequence::Save);
  save_->setIcon(QIcon::fromTheme("document-save"));
  connect(save_, &QAction::triggered, this, &SceneFileController::save);
  // the platform's Save As keys, and Ctrl+Shift+S where the platform has none (X11 without a
  // desktop's theme, the offscreen platform)
  QList<QKeySequence> saveAsKeys = QKeySequence::keyBindings(QKeySequence::SaveAs);
  if (const QKeySequence common(tr("Ctrl+Shift+S")); !saveAsKeys.contains(common)) saveAsKeys.append(common);
  saveAs_->setShortcuts(saveAsKeys);
  connect(saveAs_, &QAction::triggered, this, &SceneFileController::saveAsWithDialog);

  connect(document_, &SceneDocument::modifiedChanged, this, &SceneFileController::updateTitle);
  connect(document_, &SceneDocument::filePathChanged, this, &SceneFileController::updateTitle);
  connect(document_, &SceneDocument::sceneChanged, this, &SceneFileController::updateTitle);
}

void SceneFileController::attachRecentMenu(QMenu* menu) {
  connect(menu, &QMenu::aboutToShow, this, [this, menu] { rebuildRecentMenu(menu); });
}

void SceneFileController::setScene(const SceneFile& file, const QString& filePath) {
  const QString absolute = filePath.isEmpty() ? QString() : QFileInfo(filePath).absoluteFilePath();
  document_->reset(file, absolute);
  updateTitle();
}

bool SceneFileController::openFile(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  Result<SceneFile> scene = readSceneFile(absolute.toStdString(), workbenchBeforeRetime());
  if (scene) {
    // The workbench runs what it opens: a scene over the memory budget is refused here.
    if (auto fits = checkWorkbenchMemory(scene->scene); !fits)
      scene = fail(absolute.toStdString() + ": " + fits.error());
  }
  if (!scene) {
    showLoadError(QString::fromStdString(scene.error()));
    return false;
  }
  setScene(*scene, absolute);
  addRecentFile(absolute);
  emit message(tr("Opened %1").arg(QFileInfo(absolute).fileName()));
  return true;
}

bool SceneFileController::saveFileAs(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  const Result<std::monostate> written =
      widgets::saveBytesAtomically(absolute, QByteArray::fromStdString(sceneToJson(document_->file())));
  if (!written) {
    // "cannot write <path>: <reason>"; the old file is as it was
    const QString text = tr("Not saved: %1").arg(QString::fromStdString(written.error()));
    emit message(text);
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Save failed"), text, QMessageBox::Ok, window_);
    box->setObjectName("saveErrorBox");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    return false;
  }
  document_->markSaved(absolute);
  addRecentFile(absolute);
  updateTitle();
  emit message(tr("Saved %1").arg(QFileInfo(absolute).fileName()));
  return true;
}

bool SceneFileController::save() {
  if (document_->filePath().isEmpty()) return saveAsWithDialog();
  return saveFileAs(document_->filePath());
}

void SceneFileController::newScene() {
  if (!maybeSave()) return;
  Scene scene = Scene::paperDefaults();
  scene.name.clear();
  setScene(scene, QString());
}

void SceneFileController::openWithDialog() {
  if (!maybeSave()) return;
  const QString folder = document_->filePath().isEmpty() ? exampleScenesFolder()
                                                         : QFileInfo(document_->filePath()).absolutePath();
  const QString path = QFileDialog::getOpenFileName(
      window_, tr("Open scene"), folder, tr("PostureLab scenes (*.plab.json *.json);;All files (*)"));
  if (!path.isEmpty()) openFile(path);
}

bool SceneFileController::saveAsWithDialog() {
  QString suggestion = document_->filePath();
  if (suggestion.isEmpty())
    suggestion = QDir::home().filePath((document_->scene().name.empty()
                                            ? QStringLiteral("scene")
                                            : QString::fromStdString(document_->scene().name)) +
                                       ".plab.json");
  const QString path = QFileDialog::getSaveFileName(window_, tr("Save scene"), suggestion,
                                                    tr("PostureLab scenes (*.plab.json *.json)"));
  return !path.isEmpty() && saveFileAs(path);
}

bool SceneFileController::maybeSave() {
  if (!document_->isModified()) return true;
  const auto answer = QMessageBox::warning(
      window_, tr("Unsaved changes"), tr("The scene has unsaved changes. Save them first?"),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Save) return save();
  return answer == QMessageBox::Discard;
}

void SceneFileController::addRecentFile(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value("recentFiles").toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecentFiles) recent.removeLast();
  settings.setValue("recentFiles", recent);
}

void SceneFileController::rebuildRecentMenu(QMenu* menu) {
  menu->clear();
  const QStringList recent = QSettings().value("recentFiles").toStringList();
  for (const QString& path : recent) {
    QAction* action = menu->addAction(QFileInfo(path).fileName());
    action->setToolTip(path);
    connect(action, &QAction::triggered, this, [this, path] {
      if (maybeSave()) openFile(path);
    });
  }
  if (recent.isEmpty()) menu->addAction(tr("(none)"))->setEnabled(false);
}

void SceneFileController::updateTitle() {
  QString name;
  if (!document_->filePath().isEmpty())
    name = QFileInfo(document_->filePath()).fileName();
  else if (!document_->scene().name.empty())
    name = QString::fromStdString(document_->scene().name);
  else
    name = tr("Untitled");
  if (document_->isRecovered()) name = tr("%1 (recovered)").arg(name);
  window_->setWindowTitle(tr("%1[*] — PostureLab").arg(name));
  window_->setWindowModified(document_->isModified());
}

void SceneFileController::showLoadError(const QString& text) {
  emit message(tr("Not opened: %1").arg(text));
  auto* box = new QMessageBox(QMessageBox::Warning, tr("Cannot open scene"),
                              tr("The scene was not opened; the current scene is unchanged."),
                              QMessageBox::Ok, window_);
  box->setInformativeText(text);
  box->setObjectName("loadErrorBox");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

bool SceneFileController::eventFilter(QObject* watched, QEvent* event) {
  if (watched != window_ || (event->type() != QEvent::DragEnter && event->type() != QEvent::Drop))
    return QObject::eventFilter(watched, event);
  // QDragEnterEvent is a QDropEvent: both carry the dragged data.
  auto* drop = static_cast<QDropEvent*>(event);
  const QList<QUrl> urls = drop->mimeData()->urls();
  if (urls.isEmpty() || !urls.front().isLocalFile()) return false;
  drop->acceptProposedAction();
  if (event->type() == QEvent::Drop && maybeSave()) openFile(urls.front().toLocalFile());
  return true;
}

}  // namespace posturelab::gui
