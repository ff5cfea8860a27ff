#pragma once

#include <QObject>
#include <QString>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <optional>

#include "core/CameraModel.h"
#include "core/run/CameraPort.h"

namespace retrace::hw {

using run::Frame;

/// A source of frames. Every backend (the simulator, V4L2 devices, files, image folders)
/// implements it.
class Camera : public QObject, public run::CameraPort {
  Q_OBJECT

 public:
  ~Camera() override;

  virtual QString uri() const = 0;
  virtual bool open(QString* error) = 0;
  virtual void close() = 0;
  // grab() and model(): see run::CameraPort.

 protected:
  explicit Camera(QObject* parent = nullptr);
};

}  // namespace retrace::hw
