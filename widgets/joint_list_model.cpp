// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/joint_list_model.hpp"

#include <algorithm>

namespace posturelab::widgets {

void JointListModel::setJointCount(int joints) {
  joints = std::max(0, joints);
  if (joints == joints_) return;
  beginResetModel();
  joints_ = joints;
  endResetModel();
}

void JointListModel::setAllLabel(const QString& label) {
  if (label == allLabel_) return;
  allLabel_ = label;
  const QModelIndex first = index(0);
  emit dataChanged(first, first, {Qt::DisplayRole});
}

int JointListModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : joints_ + 1; }

QVariant JointListModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() > joints_) return {};
  const int joint = index.row() - 1;
  if (role == Qt::UserRole) return joint;
  if (role == Qt::DisplayRole || role == Qt::AccessibleTextRole)
    return joint < 0 ? allLabel_ : QObject::tr("joint %1").arg(joint + 1);
  return {};
}

}  // namespace posturelab::widgets
