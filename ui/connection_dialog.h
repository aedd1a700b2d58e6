#pragma once
// The connection dialog (issue 9, docs/hardware.md): pick a hardware profile from the user's
// profile folder and the shipped ones, see its devices and settings, edit it as JSON (checked
// as you type; the error names the field), save it as a new profile, and connect: the
// application opens the profile's devices and switches the session to them. A profile that
// cannot be opened leaves the running session as it was, with the reason in the dialog.

#include <QDialog>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include "profile_catalog.h"
#include "visnav/hardware/hardware_profile.h"

class QLabel;
class QListWidget;
class QPlainTextEdit;
class QPushButton;
class QTreeWidget;

namespace visnav::ui {

class ConnectionDialog : public QDialog {
  Q_OBJECT
 public:
  /// Opens the resolved profile (`origin`: its file, for messages) and switches the session to
  /// it; returns an empty string on success, else what went wrong.
  using Connector =
      std::function<QString(const hardware::HardwareProfile& profile, const QString& origin)>;

  /// `folders`: where profiles are listed from; `saveFolder`: where "Save as" writes;
  /// `plugins`: the installed plugins' names (a profile naming another is refused; empty = not
  /// checked).
  ConnectionDialog(std::vector<std::filesystem::path> folders, std::filesystem::path saveFolder,
                   std::vector<std::string> plugins, Connector connector,
                   QWidget* parent = nullptr);

  QListWidget* profileList() const { return list_; }
  QPlainTextEdit* editor() const { return editor_; }
  QTreeWidget* deviceTree() const { return devices_; }
  QPushButton* connectButton() const { return connect_; }
  QPushButton* saveAsButton() const { return saveAs_; }
  /// Empty while the editor holds a valid profile, else the message shown (naming the field).
  QString validationError() const { return error_; }
  /// The message of the last failed connection attempt (empty after a success).
  QString connectionError() const { return connectionError_; }
  /// Select the listed profile whose file is `file` (false when it is not listed).
  bool selectProfile(const std::filesystem::path& file);
  /// Save the editor's profile as `name` in the save folder (its "name" field set to it);
  /// returns the file, or nullopt with the reason in `error` (bad name, file exists, invalid).
  std::optional<std::filesystem::path> saveAs(const QString& name, QString& error);
  /// Connect with the editor's profile; true when the session switched.
  bool connectProfile();
  /// Re-read the profile folders.
  void reload();

 private:
  void showProfile(int row);
  void validate();
  void askSaveAs();
  std::filesystem::path currentFile() const;

  std::vector<std::filesystem::path> folders_;
  std::filesystem::path saveFolder_;
  std::vector<std::string> plugins_;
  Connector connector_;
  std::vector<ProfileFile> profiles_;
  std::optional<hardware::HardwareProfile> parsed_;
  QString error_, connectionError_;
  QListWidget* list_;
  QLabel *description_, *message_;
  QTreeWidget* devices_;
  QPlainTextEdit* editor_;
  QPushButton *saveAs_, *connect_;
};

}  // namespace visnav::ui
