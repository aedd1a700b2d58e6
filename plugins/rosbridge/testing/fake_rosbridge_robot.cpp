#include "fake_rosbridge_robot.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QHostAddress>
#include <QTimer>
#include <QWebSocket>
#include <QWebSocketServer>
#include <cmath>
#include <future>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "base64.h"

namespace visnav::rosbridge {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

struct FakeRosbridgeRobot::Server {
  FakeRobotOptions options;
  std::thread thread;
  int port = 0;

  // Shared with the callers (mutex).
  mutable std::mutex mutex;
  geometry::RobotPose pose;
  geometry::Twist2D command;
  Clock::time_point commandAt{};
  double pan = 0, tilt = 0, panRate = 0, tiltRate = 0;
  std::vector<std::pair<Clock::time_point, geometry::Twist2D>> commands;
  std::map<std::string, Clock::time_point> lastSent;  ///< per topic
  int connections = 0;
  std::vector<std::string> problems, advertised;
  bool silent = false, refuse = false;

  // Server thread only.
  QEventLoop* loop = nullptr;
  QWebSocketServer* ws = nullptr;
  std::vector<std::pair<QWebSocket*, std::vector<std::string>>> clients;  ///< with subscriptions
  std::string imageData;                                                  ///< base64 JPEG
  Clock::time_point lastTick{}, nextOdometry{}, nextImage{}, nextJoints{};

  /// Run fn on the server thread and wait for it.
  template <typename Fn>
  void onThread(Fn fn) {
    std::promise<void> done;
    QMetaObject::invokeMethod(
        ws,
        [&] {
          fn();
          done.set_value();
        },
        Qt::QueuedConnection);
    done.get_future().wait();
  }

  double stampNow() const {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
               .count() -
           options.latencyMs / 1000.0;
  }

  void problem(const std::string& p) {
    std::lock_guard lock(mutex);
    if (problems.size() < 1000) problems.push_back(p);
  }

  void publish(const std::string& topic, const json& msg) {
    const auto text = QString::fromStdString(publishOp(topic, msg));
    bool sent = false;
    for (auto& [socket, subs] : clients)
      for (const auto& s : subs)
        if (s == topic) {
          socket->sendTextMessage(text);
          sent = true;
        }
    if (sent) {
      std::lock_guard lock(mutex);
      lastSent[topic] = Clock::now();
    }
  }

  void receive(QWebSocket* socket, const QString& text) {
    json doc;
    try {
      doc = json::parse(text.toStdString());
    } catch (const json::exception&) {
      problem("not JSON: " + text.left(80).toStdString());
      return;
    }
    const std::string op = doc.value("op", "");
    const std::string topic = doc.value("topic", "");
    for (auto& [s, subs] : clients) {
      if (s != socket) continue;
      if (op == "subscribe") {
        subs.push_back(topic);
      } else if (op == "unsubscribe") {
        std::erase(subs, topic);
      } else if (op == "advertise") {
        std::lock_guard lock(mutex);
        advertised.push_back(topic + " " + doc.value("type", ""));
      } else if (op == "unadvertise") {
        std::lock_guard lock(mutex);
        std::erase_if(advertised,
                      [&](const std::string& a) { return a.rfind(topic + " ", 0) == 0; });
      } else if (op == "publish") {
        publishReceived(topic, doc.contains("msg") ? doc["msg"] : json());
      } else {
        problem("unknown op " + op);
        socket->sendTextMessage(QString::fromStdString(
            json{{"op", "status"}, {"level", "error"}, {"msg", "unknown op " + op}}.dump()));
      }
    }
  }

  void publishReceived(const std::string& topic, const json& msg) {
    try {
      if (topic == options.cmdVelTopic) {
        const auto twist = parseTwist(msg, topic);
        std::lock_guard lock(mutex);
        command = twist;
        commandAt = Clock::now();
        commands.emplace_back(commandAt, twist);
      } else if (topic == options.panTiltCommandTopic) {
        if (!msg.contains("data") || !msg["data"].is_array() || msg["data"].size() != 2)
          throw ProtocolError(topic + ": msg.data: expected [pan_rate, tilt_rate]");
        std::lock_guard lock(mutex);
        panRate = msg["data"][0].get<double>();
        tiltRate = msg["data"][1].get<double>();
      } else {
        problem("publish on unknown topic " + topic);
      }
    } catch (const std::exception& e) {
      problem(e.what());
    }
  }

  /// Every 5 ms: integrate the commanded twist (eq. 2.25) and publish what is due.
  void tick() {
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - lastTick).count();
    lastTick = now;
    OdometrySample odo;
    bool quiet;
    {
      std::lock_guard lock(mutex);
      // The base driver's own timeout: without a new cmd_vel it stops.
      if (now - commandAt > std::chrono::duration<double>(options.cmdTimeoutS)) command = {};
      pose.x += command.v * std::sin(pose.theta) * dt;
      pose.z += command.v * std::cos(pose.theta) * dt;
      pose.theta = geometry::wrapAngle(pose.theta + command.omega * dt);
      pan += panRate * dt;
      tilt += tiltRate * dt;
      odo.pose = pose;
      odo.twist = command;
      quiet = silent;
    }
    if (quiet) return;
    const double stamp = stampNow();
    if (now >= nextOdometry) {
      nextOdometry = now + std::chrono::microseconds(static_cast<long>(1e6 / options.odometryHz));
      odo.header = {stamp, options.odomFrame};
      odo.childFrameId = options.baseFrame;
      publish(options.odometryTopic, odometryMsg(odo, options.version));
    }
    if (options.imageHz > 0 && now >= nextImage) {
      nextImage = now + std::chrono::microseconds(static_cast<long>(1e6 / options.imageHz));
      publish(options.imageTopic,
              compressedImageMsg(imageData, "jpeg", stamp, options.cameraFrame, options.version));
    }
    if (options.jointStatesHz > 0 && now >= nextJoints) {
      nextJoints = now + std::chrono::microseconds(static_cast<long>(1e6 / options.jointStatesHz));
      double p, t;
      {
        std::lock_guard lock(mutex);
        p = pan;
        t = tilt;
      }
      publish(options.jointStatesTopic,
              jointStateMsg({options.panJoint, options.tiltJoint, "wheel_left"}, {p, t, 0.0}, stamp,
                            options.version));
    }
  }

  void run(std::promise<void>& started) {
    int argc = 1;
    char name[] = "fake-rosbridge";
    char* argv[] = {name, nullptr};
    std::unique_ptr<QCoreApplication> app;
    if (!QCoreApplication::instance()) app = std::make_unique<QCoreApplication>(argc, argv);
    {
      QEventLoop l;
      QWebSocketServer server("fake-rosbridge", QWebSocketServer::NonSecureMode);
      QTimer timer;
      loop = &l;
      ws = &server;
      // A test pattern: the image the robot's camera sends.
      cv::Mat img(options.imageHeight, options.imageWidth, CV_8UC3, cv::Scalar(90, 120, 60));
      for (int i = 0; i < 8; ++i)
        cv::circle(img, {20 + 37 * i, options.imageHeight / 2}, 10 + 2 * i,
                   cv::Scalar(255 - 20 * i, 30 * i, 128), -1);
      std::vector<std::uint8_t> jpeg;
      cv::imencode(".jpg", img, jpeg);
      imageData = base64Encode(jpeg.data(), jpeg.size());
      server.listen(QHostAddress::LocalHost, 0);
      port = server.serverPort();
      QObject::connect(&server, &QWebSocketServer::newConnection, [this] {
        while (auto* socket = ws->nextPendingConnection()) {
          bool refused;
          {
            std::lock_guard lock(mutex);
            refused = refuse;
            if (!refused) ++connections;
          }
          if (refused) {
            socket->abort();
            socket->deleteLater();
            continue;
          }
          clients.emplace_back(socket, std::vector<std::string>{});
          QObject::connect(socket, &QWebSocket::textMessageReceived,
                           [this, socket](const QString& t) { receive(socket, t); });
          QObject::connect(socket, &QWebSocket::disconnected, [this, socket] {
            std::erase_if(clients, [socket](const auto& c) { return c.first == socket; });
            socket->deleteLater();
          });
        }
      });
      lastTick = Clock::now();
      QObject::connect(&timer, &QTimer::timeout, [this] { tick(); });
      timer.setTimerType(Qt::PreciseTimer);
      timer.start(5);
      started.set_value();
      l.exec();
      for (auto& [socket, subs] : clients) {
        socket->abort();
        delete socket;
      }
      clients.clear();
      server.close();
    }
  }
};

FakeRosbridgeRobot::FakeRosbridgeRobot(FakeRobotOptions options)
    : server_(std::make_unique<Server>()) {
  server_->options = std::move(options);
  std::promise<void> started;
  auto ready = started.get_future();
  server_->thread = std::thread([this, &started] { server_->run(started); });
  ready.wait();
}

FakeRosbridgeRobot::~FakeRosbridgeRobot() {
  QMetaObject::invokeMethod(
      server_->ws, [this] { server_->loop->quit(); }, Qt::QueuedConnection);
  server_->thread.join();
}

std::string FakeRosbridgeRobot::url() const {
  return "ws://127.0.0.1:" + std::to_string(server_->port);
}

void FakeRosbridgeRobot::dropConnections(bool refuseNew) {
  server_->onThread([this, refuseNew] {
    {
      std::lock_guard lock(server_->mutex);
      server_->refuse = refuseNew;
    }
    // abort(): the TCP connection goes at once, as when a cable is pulled or rosbridge dies.
    auto clients = server_->clients;
    for (auto& [socket, subs] : clients) socket->abort();
  });
}

void FakeRosbridgeRobot::acceptConnections() {
  server_->onThread([this] {
    std::lock_guard lock(server_->mutex);
    server_->refuse = false;
  });
}

void FakeRosbridgeRobot::setSilent(bool silent) {
  server_->onThread([this, silent] {
    std::lock_guard lock(server_->mutex);
    server_->silent = silent;
  });
}

void FakeRosbridgeRobot::sendRaw(const std::string& text) {
  server_->onThread([this, text] {
    for (auto& [socket, subs] : server_->clients)
      socket->sendTextMessage(QString::fromStdString(text));
  });
}

geometry::RobotPose FakeRosbridgeRobot::pose() const {
  std::lock_guard lock(server_->mutex);
  return server_->pose;
}

geometry::Twist2D FakeRosbridgeRobot::commanded() const {
  std::lock_guard lock(server_->mutex);
  return server_->command;
}

double FakeRosbridgeRobot::pan() const {
  std::lock_guard lock(server_->mutex);
  return server_->pan;
}

std::optional<FakeRosbridgeRobot::SteadyTime> FakeRosbridgeRobot::zeroCommandSince(
    SteadyTime t) const {
  std::lock_guard lock(server_->mutex);
  for (const auto& [at, twist] : server_->commands)
    if (at >= t && twist.v == 0 && twist.omega == 0) return at;
  return std::nullopt;
}

std::optional<FakeRosbridgeRobot::SteadyTime> FakeRosbridgeRobot::motionCommandSince(
    SteadyTime t) const {
  std::lock_guard lock(server_->mutex);
  for (const auto& [at, twist] : server_->commands)
    if (at >= t && (twist.v != 0 || twist.omega != 0)) return at;
  return std::nullopt;
}

FakeRosbridgeRobot::SteadyTime FakeRosbridgeRobot::lastSent(const std::string& topic) const {
  std::lock_guard lock(server_->mutex);
  const auto it = server_->lastSent.find(topic);
  return it == server_->lastSent.end() ? SteadyTime{} : it->second;
}

int FakeRosbridgeRobot::connections() const {
  std::lock_guard lock(server_->mutex);
  return server_->connections;
}

int FakeRosbridgeRobot::openConnections() const {
  int n = 0;
  const_cast<Server&>(*server_).onThread([&] { n = static_cast<int>(server_->clients.size()); });
  return n;
}

std::vector<std::string> FakeRosbridgeRobot::subscribed() const {
  std::vector<std::string> out;
  const_cast<Server&>(*server_).onThread([&] {
    for (const auto& [socket, subs] : server_->clients)
      out.insert(out.end(), subs.begin(), subs.end());
  });
  return out;
}

std::vector<std::string> FakeRosbridgeRobot::advertised() const {
  std::lock_guard lock(server_->mutex);
  return server_->advertised;
}

std::vector<std::string> FakeRosbridgeRobot::problems() const {
  std::lock_guard lock(server_->mutex);
  return server_->problems;
}

std::size_t FakeRosbridgeRobot::commandsReceived() const {
  std::lock_guard lock(server_->mutex);
  return server_->commands.size();
}

}  // namespace visnav::rosbridge
