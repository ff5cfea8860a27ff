#include "hardware/Camera.h"

namespace retrace::hw {

Camera::Camera(QObject* parent) : QObject(parent) {}

Camera::~Camera() = default;

}  // namespace retrace::hw
