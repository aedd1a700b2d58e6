#include "rosbridge_protocol.h"

#include <nlohmann/json.hpp>

namespace visnav::rosbridge {

using nlohmann::json;

std::string advertiseOp(const std::string& topic, const std::string& type) {
  return json{{"op", "advertise"}, {"id", "advertise:" + topic}, {"topic", topic}, {"type", type}}
      .dump();
}

std::string unadvertiseOp(const std::string& topic) {
  return json{{"op", "unadvertise"}, {"id", "advertise:" + topic}, {"topic", topic}}.dump();
}

std::string subscribeOp(const std::string& topic, const std::string& type, int throttleMs,
                        int queueLength) {
  return json{{"op", "subscribe"}, {"id", "subscribe:" + topic},  {"topic", topic},
              {"type", type},      {"throttle_rate", throttleMs}, {"queue_length", queueLength}}
      .dump();
}

std::string unsubscribeOp(const std::string& topic) {
  return json{{"op", "unsubscribe"}, {"id", "subscribe:" + topic}, {"topic", topic}}.dump();
}

std::string publishOp(const std::string& topic, const json& msg) {
  return json{{"op", "publish"}, {"topic", topic}, {"msg", msg}}.dump();
}

Incoming parseIncoming(const std::string& text, json& doc) {
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range (1e99999)
    throw ProtocolError("message: not JSON (" + std::to_string(text.size()) +
                        " bytes): " + e.what());
  }
  if (!doc.is_object()) throw ProtocolError("message: expected a JSON object");
  const auto op = doc.find("op");
  if (op == doc.end() || !op->is_string()) throw ProtocolError("message: op: expected a string");
  Incoming in;
  in.op = op->get<std::string>();
  if (in.op == "publish") {
    const auto topic = doc.find("topic");
    if (topic == doc.end() || !topic->is_string() || topic->get<std::string>().empty())
      throw ProtocolError("message: publish: topic: expected a non-empty string");
    in.topic = topic->get<std::string>();
    const auto msg = doc.find("msg");
    if (msg == doc.end() || !msg->is_object())
      throw ProtocolError(in.topic + ": msg: expected an object");
    in.kind = Incoming::Kind::Publish;
    in.msg = &*msg;
  } else if (in.op == "status") {
    in.kind = Incoming::Kind::Status;
    const auto level = doc.find("level");
    const auto msg = doc.find("msg");
    in.level = level != doc.end() && level->is_string() ? level->get<std::string>() : "";
    in.text = msg != doc.end() && msg->is_string() ? msg->get<std::string>() : "";
  }
  return in;
}

}  // namespace visnav::rosbridge
