#include "connection_dialog.h"

#include <QApplication>
#include <QDialogButtonBox>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSplitter>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace visnav::ui {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

QString readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return QString::fromStdString(s.str());
}

QString valueText(const json& v) {
  return QString::fromStdString(v.is_string() ? v.get<std::string>() : v.dump());
}

}  // namespace

ConnectionDialog::ConnectionDialog(std::vector<fs::path> folders, fs::path saveFolder,
                                   std::vector<std::string> plugins, Connector connector,
                                   QWidget* parent)
    : QDialog(parent),
      folders_(std::move(folders)),
      saveFolder_(std::move(saveFolder)),
      plugins_(std::move(plugins)),
      connector_(std::move(connector)) {
  setObjectName("connectionDialog");
  setWindowTitle(tr("Connect to hardware"));
  resize(1000, 640);

  list_ = new QListWidget;
  list_->setObjectName("profileList");
  list_->setMinimumWidth(220);
  description_ = new QLabel;
  description_->setWordWrap(true);
  devices_ = new QTreeWidget;
  devices_->setObjectName("profileDevices");
  devices_->setHeaderLabels({tr("Device / setting"), tr("Provides / value")});
  devices_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  editor_ = new QPlainTextEdit;
  editor_->setObjectName("profileEditor");
  editor_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  editor_->setLineWrapMode(QPlainTextEdit::NoWrap);
  message_ = new QLabel;
  message_->setObjectName("profileMessage");
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* right = new QWidget;
  auto* rl = new QVBoxLayout(right);
  rl->setContentsMargins(0, 0, 0, 0);
  rl->addWidget(description_);
  auto* split = new QSplitter(Qt::Vertical);
  split->addWidget(devices_);
  split->addWidget(editor_);
  split->setStretchFactor(0, 2);
  split->setStretchFactor(1, 3);
  rl->addWidget(split, 1);
  rl->addWidget(message_);

  auto* body = new QSplitter(Qt::Horizontal);
  body->addWidget(list_);
  body->addWidget(right);
  body->setStretchFactor(1, 1);

  auto* buttons = new QDialogButtonBox;
  saveAs_ = buttons->addButton(tr("Save as new profile…"), QDialogButtonBox::ActionRole);
  connect_ = buttons->addButton(tr("Connect"), QDialogButtonBox::AcceptRole);
  buttons->addButton(QDialogButtonBox::Close);
  connect_->setDefault(true);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(body, 1);
  layout->addWidget(buttons);

  connect(list_, &QListWidget::currentRowChanged, this, &ConnectionDialog::showProfile);
  connect(editor_, &QPlainTextEdit::textChanged, this, &ConnectionDialog::validate);
  connect(saveAs_, &QPushButton::clicked, this, &ConnectionDialog::askSaveAs);
  connect(connect_, &QPushButton::clicked, this, [this] { connectProfile(); });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  reload();
}

void ConnectionDialog::reload() {
  const auto selected = currentFile();
  profiles_ = listProfiles(folders_);
  list_->blockSignals(true);
  list_->clear();
  for (const auto& p : profiles_) {
    auto* item = new QListWidgetItem(p.name, list_);
    item->setToolTip(QString::fromStdString(p.file.string()) +
                     (p.error.isEmpty() ? QString() : "\n" + p.error));
    if (!p.error.isEmpty()) item->setForeground(QColor(0xb0, 0x30, 0x30));
  }
  list_->blockSignals(false);
  if (!selected.empty() && selectProfile(selected)) return;
  if (!profiles_.empty()) list_->setCurrentRow(0);
}

bool ConnectionDialog::selectProfile(const fs::path& file) {
  for (std::size_t i = 0; i < profiles_.size(); ++i)
    if (profiles_[i].file == file) {
      list_->setCurrentRow(int(i));
      showProfile(int(i));
      return true;
    }
  return false;
}

fs::path ConnectionDialog::currentFile() const {
  const int row = list_ ? list_->currentRow() : -1;
  if (row < 0 || row >= int(profiles_.size())) return {};
  return profiles_[std::size_t(row)].file;
}

void ConnectionDialog::showProfile(int row) {
  if (row < 0 || row >= int(profiles_.size())) return;
  const auto& p = profiles_[std::size_t(row)];
  description_->setText(QStringLiteral("<b>%1</b> — %2<br><small>%3</small>")
                            .arg(p.name.toHtmlEscaped(), p.description.toHtmlEscaped(),
                                 QString::fromStdString(p.file.string()).toHtmlEscaped()));
  editor_->setPlainText(readText(p.file));  // validates
}

void ConnectionDialog::validate() {
  parsed_.reset();
  devices_->clear();
  const auto file = currentFile();
  const std::string text = editor_->toPlainText().toStdString();
  try {
    auto profile = hardware::resolveHardwareProfile(text, file.empty() ? "profile" : file);
    for (std::size_t i = 0; i < profile.devices.size(); ++i) {
      const auto& d = profile.devices[i];
      if (!plugins_.empty() &&
          std::find(plugins_.begin(), plugins_.end(), d.plugin) == plugins_.end()) {
        std::string known;
        for (const auto& n : plugins_) known += (known.empty() ? "" : ", ") + n;
        throw hardware::ProfileError(file.string() + ": devices[" + std::to_string(i) +
                                     "].plugin: no plugin \"" + d.plugin +
                                     "\" is installed (installed: " + known + ")");
      }
    }
    for (const auto& d : profile.devices) {
      auto* item = new QTreeWidgetItem(devices_);
      item->setText(0, QString::fromStdString(d.plugin));
      QStringList roles;
      if (d.provides)
        for (const auto& r : *d.provides) roles << QString::fromStdString(r);
      item->setText(1, roles.isEmpty() ? tr("everything it offers") : roles.join(", "));
      const auto settings = json::parse(d.settingsJson);
      for (auto it = settings.begin(); it != settings.end(); ++it) {
        auto* s = new QTreeWidgetItem(item);
        s->setText(0, QString::fromStdString(it.key()));
        s->setText(1, valueText(it.value()));
        s->setToolTip(1, s->text(1));
      }
    }
    devices_->expandAll();
    parsed_ = std::move(profile);
    error_.clear();
    message_->setStyleSheet("color: #2d7d2d;");
    message_->setText(tr("Valid profile: %n device entries.", "", int(parsed_->devices.size())));
  } catch (const std::exception& e) {
    error_ = QString::fromUtf8(e.what());
    message_->setStyleSheet("color: #b03030; font-weight: bold;");
    message_->setText(error_);
  }
  connect_->setEnabled(parsed_.has_value());
  saveAs_->setEnabled(parsed_.has_value());
}

std::optional<fs::path> ConnectionDialog::saveAs(const QString& name, QString& error) {
  if (!parsed_) {
    error = tr("The profile is not valid: %1").arg(error_);
    return std::nullopt;
  }
  static const QRegularExpression valid("^[A-Za-z0-9][A-Za-z0-9_.-]*$");
  if (!valid.match(name).hasMatch()) {
    error = tr("\"%1\": a profile name uses letters, digits, '-', '_' and '.'").arg(name);
    return std::nullopt;
  }
  const fs::path file = saveFolder_ / (name.toStdString() + ".json");
  std::error_code ec;
  if (fs::exists(file, ec)) {
    error = tr("%1 already exists; choose another name").arg(QString::fromStdString(file.string()));
    return std::nullopt;
  }
  json j = json::parse(editor_->toPlainText().toStdString());
  j["name"] = name.toStdString();
  std::string text = j.dump(2) + "\n";
  // Files named relative to the profile's folder stay where they are.
  const auto source = currentFile();
  if (!source.empty()) {
    const auto dir = fs::absolute(source).parent_path().lexically_normal();
    if (dir != fs::absolute(saveFolder_).lexically_normal()) {
      const std::string key = "${profile_dir}";
      for (auto pos = text.find(key); pos != std::string::npos;
           pos = text.find(key, pos + dir.string().size()))
        text.replace(pos, key.size(), dir.string());
    }
  }
  fs::create_directories(saveFolder_, ec);
  const fs::path partial = file.string() + ".partial";
  {
    std::ofstream out(partial, std::ios::binary);
    out << text;
    if (!out.flush()) {
      error = tr("%1: cannot write the file").arg(QString::fromStdString(partial.string()));
      fs::remove(partial, ec);
      return std::nullopt;
    }
  }
  fs::rename(partial, file, ec);
  if (ec) {
    error = tr("%1: %2").arg(QString::fromStdString(file.string()),
                             QString::fromStdString(ec.message()));
    return std::nullopt;
  }
  reload();
  selectProfile(file);
  return file;
}

void ConnectionDialog::askSaveAs() {
  bool ok = false;
  const QString name = QInputDialog::getText(this, tr("Save profile"),
                                             tr("Name of the new profile (saved in %1):")
                                                 .arg(QString::fromStdString(saveFolder_.string())),
                                             QLineEdit::Normal, QString(), &ok);
  if (!ok) return;
  QString error;
  if (!saveAs(name, error)) {
    message_->setStyleSheet("color: #b03030; font-weight: bold;");
    message_->setText(error);
  }
}

bool ConnectionDialog::connectProfile() {
  if (!parsed_ || !connector_) return false;
  QApplication::setOverrideCursor(Qt::WaitCursor);
  const auto file = currentFile();
  connectionError_ = connector_(*parsed_, QString::fromStdString(file.string()));
  QApplication::restoreOverrideCursor();
  if (connectionError_.isEmpty()) {
    accept();
    return true;
  }
  message_->setStyleSheet("color: #b03030; font-weight: bold;");
  message_->setText(
      tr("Could not connect; the current session goes on unchanged.\n%1").arg(connectionError_));
  return false;
}

}  // namespace visnav::ui
