#pragma once
// Icons that follow the palette: a monochrome SVG from resources/icons, drawn in the palette's
// button-text colour (or highlighted-text colour when selected) at whatever size and device
// pixel ratio is asked, so icons are crisp on high-DPI screens and readable on light and dark
// themes. Needs Qt's SVG icon engine (Debian: libqt6svg6).

#include <QIcon>
#include <QString>

namespace visnav::ui {

/// A palette-tinted icon from an SVG resource (":/icons/…"). With keepColours the SVG's own
/// colours are kept (the e-stop icon).
QIcon themedIcon(const QString& resource, bool keepColours = false);

}  // namespace visnav::ui
