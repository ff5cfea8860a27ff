#pragma once

#include <QJsonObject>
#include <QString>
#include <cstdint>

#include "core/dataset/Dataset.h"

namespace retrace::dataset {

/// The "recording" object of dataset.json: whether it completed, its counts and any failure.
QJsonObject completionJson(bool complete, std::uint64_t frames, std::uint64_t dropped,
                           const QString& failure);

/// Writes dataset.json (atomically).
bool writeDatasetInfo(const QString& path, const DatasetInfo& info, const QJsonObject& recording,
                      QString* error);

/// Reads dataset.json; false with *error naming the file and the field.
bool readDatasetInfo(const QString& path, DatasetInfo* info, QString* error);

}  // namespace retrace::dataset
