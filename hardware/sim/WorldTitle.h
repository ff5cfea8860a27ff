#pragma once

#include <QString>

namespace retrace::sim {

struct World;

/// The world's name as the operator reads it: a built-in world's name translated (the names live
/// in resources/worlds/*.json, which lupdate does not read, so they are listed in WorldTitle.cpp),
/// any other world's name as its file gives it.
QString worldTitle(const World& world);

/// The names of the built-in worlds that worldTitle() translates, in English.
QStringList translatableBuiltinWorldNames();

}  // namespace retrace::sim
