// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The torque plot's joint choices ("all joints", "joint 1" … "joint n") as a list model whose
/// rows are made when asked for: changing n costs O(1), not O(n) item insertions, so a
/// thousand-link arm's selector is as cheap to refill as a three-link one's.

#include <QAbstractListModel>
#include <QString>

namespace posturelab::widgets {

class JointListModel : public QAbstractListModel {
 public:
  explicit JointListModel(QObject* parent = nullptr) : QAbstractListModel(parent) {}

  /// n joints: rows "all" + n. Resets the model only when n changes.
  void setJointCount(int joints);
  int jointCount() const { return joints_; }
  /// The label of the "all joints" row (e.g. "all joints (heat map)").
  void setAllLabel(const QString& label);

  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  /// DisplayRole: the label; Qt::UserRole: the joint (0-based), −1 for "all".
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;

 private:
  int joints_ = 0;
  QString allLabel_;
};

}  // namespace posturelab::widgets
