#pragma once
// Parameters from the ROS parameter server (XmlRpc values, as `rosparam load params.yaml`
// stores them) back into a YAML document, so the node reads them with the same
// liosam::parseConfig that reads params.yaml for `liosam run`.
#include <string>

#include <xmlrpcpp/XmlRpcValue.h>

namespace liosam::node {

/// `value` as a YAML document `{root_key: value}`. Booleans, integers, doubles (17
/// significant digits, so they survive exactly), strings (double-quoted, so "true" stays a
/// string), arrays and structs map onto YAML. Throws liosam::ConfigError naming the key for
/// a DateTime, Base64 or invalid value.
std::string xmlRpcToYaml(const XmlRpc::XmlRpcValue& value, const std::string& root_key);

}  // namespace liosam::node
