#pragma once
// Text from the session's std::string to Qt's QString (UTF-8).

#include <QString>
#include <string>

namespace nxtmap::gui {

inline QString Q(const std::string& s) { return QString::fromStdString(s); }

}  // namespace nxtmap::gui
