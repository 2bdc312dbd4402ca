#include "liosam/node/xmlrpc_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include "liosam/core/config.hpp"

namespace liosam::node {
namespace {

void emit(XmlRpc::XmlRpcValue& value, const std::string& key, YAML::Emitter& out) {
  switch (value.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      out << static_cast<bool>(value);
      return;
    case XmlRpc::XmlRpcValue::TypeInt:
      out << static_cast<int>(value);
      return;
    case XmlRpc::XmlRpcValue::TypeDouble:
      out << static_cast<double>(value);
      return;
    case XmlRpc::XmlRpcValue::TypeString:
      out << YAML::DoubleQuoted << static_cast<std::string&>(value);
      return;
    case XmlRpc::XmlRpcValue::TypeArray:
      out << YAML::Flow << YAML::BeginSeq;
      for (int i = 0; i < value.size(); ++i) emit(value[i], key + "[" + std::to_string(i) + "]", out);
      out << YAML::EndSeq;
      return;
    case XmlRpc::XmlRpcValue::TypeStruct:
      out << YAML::Block << YAML::BeginMap;
      for (auto& [name, member] : value) {
        out << YAML::Key << YAML::DoubleQuoted << name << YAML::Value;
        emit(member, key + "/" + name, out);
      }
      out << YAML::EndMap;
      return;
    default:
      throw ConfigError("parameter server: key '" + key +
                        "' has a type params.yaml cannot hold (date, binary or invalid)");
  }
}

}  // namespace

std::string xmlRpcToYaml(const XmlRpc::XmlRpcValue& value, const std::string& root_key) {
  XmlRpc::XmlRpcValue copy = value;  // the conversion operators are not const
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap << YAML::Key << root_key << YAML::Value;
  emit(copy, root_key, out);
  out << YAML::EndMap;
  if (!out.good()) throw ConfigError("parameter server: cannot convert '" + root_key + "': " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

}  // namespace liosam::node
