// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/document/autosave_store.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>

#include <algorithm>

#include <unistd.h>

#include "app/gui/document/workbench_retime.hpp"
#include "posturelab/core/atomic_file.hpp"
#include "posturelab/io/scene_json.hpp"

namespace posturelab::gui {
namespace {

constexpr const char* kSidecarFormat = "posturelab-autosave";
constexpr const char* kSessionLockPrefix = "session-";

std::optional<AutosaveRecord> readSidecar(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly) || file.size() > 64 * 1024) return std::nullopt;
  const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
  if (json.value("format").toString() != QLatin1String(kSidecarFormat) || json.value("version").toInt() != 1)
    return std::nullopt;
  AutosaveRecord record;
  record.session = json.value("session").toString();
  // The session names files: letters, digits and '-' only (a QUuid without braces).
  if (record.session.isEmpty() ||
      !std::all_of(record.session.begin(), record.session.end(),
                   [](QChar c) { return c.isLetterOrNumber() || c == QLatin1Char('-'); }))
    return std::nullopt;
  if (QFileInfo(path).fileName() != record.session + ".json") return std::nullopt;
  record.pid = json.value("pid").toInteger();
  record.originalFile = json.value("original").toString();
  record.saved = QDateTime::fromString(json.value("saved").toString(), Qt::ISODate);
  record.sceneName = json.value("name").toString();
  return record;
}

}  // namespace

QString autosaveFolder() {
  QString state = qEnvironmentVariable("XDG_STATE_HOME");
  if (QStandardPaths::isTestModeEnabled())
    state = QDir::home().filePath(QStringLiteral(".qttest/state"));
  else if (state.isEmpty() || QDir::isRelativePath(state))  // the XDG rule: a relative path is ignored
    state = QDir::home().filePath(QStringLiteral(".local/state"));
  return QDir(state).filePath(QStringLiteral("posturelab/autosave"));
}

AutosaveStore::AutosaveStore(QString folder, QString session) : folder_(std::move(folder)), session_(std::move(session)) {}

QString AutosaveStore::scenePath() const { return QDir(folder_).filePath(session_ + ".plab.json"); }
QString AutosaveStore::sidecarPath() const { return QDir(folder_).filePath(session_ + ".json"); }

bool AutosaveStore::claim() {
  if (lock_) return true;
  if (!QDir().mkpath(folder_)) return false;
  auto locked = OutputLock::acquire(folder_.toStdString(), kSessionLockPrefix + session_.toStdString(), "posturelab");
  if (!locked) return false;
  lock_.emplace(std::move(locked).value());
  return true;
}

Result<std::monostate> AutosaveStore::write(const SceneFile& file, const QString& originalFile) {
  if (!QDir().mkpath(folder_)) return fail(FailureKind::Io, "cannot create the autosave folder " + folder_.toStdString());
  if (!claim()) return fail(FailureKind::Io, "cannot lock the autosave session in " + folder_.toStdString());
  QJsonObject sidecar{{"format", kSidecarFormat},
                      {"version", 1},
                      {"session", session_},
                      {"pid", static_cast<qint64>(::getpid())},
                      {"original", originalFile},
                      {"saved", QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs)},
                      {"name", QString::fromStdString(file.scene.name)},
                      {"scene", QFileInfo(scenePath()).fileName()}};
  StagedFiles files;  // the scene first, then the sidecar that names it
  if (auto staged = files.stage(scenePath().toStdString(), sceneToJson(file)); !staged) return staged;
  if (auto staged = files.stage(sidecarPath().toStdString(), QJsonDocument(sidecar).toJson().toStdString()); !staged)
    return staged;
  return files.commit();
}

void AutosaveStore::removeFiles() {
  QFile::remove(sidecarPath());  // the sidecar first: a scene without one is never offered
  QFile::remove(scenePath());
}

void AutosaveStore::end() {
  removeFiles();
  if (lock_) {
    QFile::remove(QString::fromStdString(lock_->path()));
    lock_.reset();
  }
}

std::vector<OrphanedAutosave> claimOrphanedAutosaves(const QString& folder) {
  std::vector<OrphanedAutosave> orphans;
  const QStringList sidecars = QDir(folder).entryList({QStringLiteral("*.json")}, QDir::Files);
  for (const QString& name : sidecars) {
    if (name.endsWith(QLatin1String(".plab.json"))) continue;
    const auto record = readSidecar(QDir(folder).filePath(name));
    if (!record) continue;
    auto store = std::make_unique<AutosaveStore>(folder, record->session);
    if (!QFile::exists(store->scenePath()) || !store->claim()) continue;  // still running, or no scene
    orphans.push_back({*record, std::move(store)});
  }
  std::sort(orphans.begin(), orphans.end(),
            [](const OrphanedAutosave& a, const OrphanedAutosave& b) { return a.record.saved > b.record.saved; });
  return orphans;
}

Result<SceneFile> readAutosavedScene(const AutosaveStore& store) {
  return readSceneFile(store.scenePath().toStdString(), workbenchBeforeRetime());
}

}  // namespace posturelab::gui
