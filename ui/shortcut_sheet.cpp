#include "shortcut_sheet.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace visnav::ui {

QList<QPair<QString, QString>> ShortcutSheet::rows() {
  return {
      {tr("Space"), tr("EMERGENCY STOP — works everywhere, also while typing")},
      {tr("Up / W"), tr("Drive forward (while held)")},
      {tr("Down / S"), tr("Drive backward (while held)")},
      {tr("Left / A"), tr("Turn left (while held)")},
      {tr("Right / D"), tr("Turn right (while held)")},
      {tr("J / L"), tr("Pan the camera left / right (while held)")},
      {tr("I / K"), tr("Tilt the camera up / down (while held)")},
      {tr("C"), tr("Capture a waypoint (Teach panel; press again to confirm a weak one)")},
      {tr("(release)"), tr("Releasing the keys or leaving the window stops the robot")},
      {tr("Mouse on 3D view"), tr("Drag: orbit · right-drag / Shift+drag: pan · wheel: zoom · "
                                  "double-click: reset view")},
      {tr("F1 or ?"), tr("This cheat sheet")},
      {tr("Ctrl+Shift+R"), tr("Reset the window layout")},
      {tr("Ctrl+R"), tr("Record the running session / stop recording")},
      {tr("Ctrl+O"), tr("Open a recording in the Replay panel")},
      {tr("Ctrl+T / Ctrl+Return / Esc"),
       tr("Global servoing panel (when it has focus): train the cost model / run / stop")},
      {tr("Ctrl+Shift+H"), tr("Connect to hardware (pick or edit a profile)")},
      {tr("Ctrl+Q"), tr("Quit")},
  };
}

ShortcutSheet::ShortcutSheet(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Keyboard shortcuts"));
  const auto all = rows();
  auto* table = new QTableWidget(all.size(), 2, this);
  table->setHorizontalHeaderLabels({tr("Keys"), tr("Action")});
  table->verticalHeader()->hide();
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->setSelectionMode(QAbstractItemView::NoSelection);
  table->setFocusPolicy(Qt::NoFocus);
  table->setWordWrap(true);
  for (int i = 0; i < all.size(); ++i) {
    auto* key = new QTableWidgetItem(all[i].first);
    QFont f = key->font();
    f.setBold(true);
    key->setFont(f);
    table->setItem(i, 0, key);
    table->setItem(i, 1, new QTableWidgetItem(all[i].second));
  }
  table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
  table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table->setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  auto* note = new QLabel(tr("Driving keys act while the operator window has focus and no text "
                             "field is being edited. After an emergency stop only the Resume "
                             "button clears it."),
                          this);
  note->setWordWrap(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(table);
  layout->addWidget(note);
  layout->addWidget(buttons);
  const int h = fontMetrics().height();
  resize(h * 44, h * (all.size() * 3 / 2 + 8));
}

}  // namespace visnav::ui
