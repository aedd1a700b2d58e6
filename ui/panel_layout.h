#pragma once
// The left column of a tool panel (servo, global servoing): the panel's controls in a vertical
// scroll area exactly as wide as they need, added to `layout`.

class QBoxLayout;
class QScrollArea;
class QWidget;

namespace visnav::ui {

QScrollArea* addControlsColumn(QBoxLayout* layout, QWidget* controls, QWidget* parent);

}  // namespace visnav::ui
