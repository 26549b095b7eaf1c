#include <cstdlib>
#include <sstream>
#include <vector>

#include "acda/error.hpp"
#include "acda/uq/distributions.hpp"

namespace acda::uq {

namespace {
constexpr const char* kAllowed =
    "must be uniform:LO,HI | normal:MU,SIGMA | exponential:RATE | beta:A,B | beta:A,B,LO,HI | "
    "truncated_normal:MU,SIGMA,LO,HI";

std::vector<double> parse_numbers(const std::string& field, const std::string& whole,
                                  const std::string& list) {
  std::vector<double> numbers;
  std::stringstream items(list);
  std::string item;
  while (std::getline(items, item, ',')) {
    char* end = nullptr;
    const double value = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size())
      throw InvalidArgument(field, whole, kAllowed);
    numbers.push_back(value);
  }
  return numbers;
}

// The distribution `family` with parameters `p`; null for an unknown family or a wrong count.
std::shared_ptr<const Distribution> make_distribution(const std::string& family,
                                                      const std::vector<double>& p) {
  if (family == "uniform" && p.size() == 2)
    return std::make_shared<Uniform>(p[0], p[1]);
  if (family == "normal" && p.size() == 2)
    return std::make_shared<Normal>(p[0], p[1]);
  if (family == "exponential" && p.size() == 1)
    return std::make_shared<Exponential>(p[0]);
  if (family == "beta" && p.size() == 2)
    return std::make_shared<Beta>(p[0], p[1]);
  if (family == "beta" && p.size() == 4)
    return std::make_shared<Beta>(p[0], p[1], p[2], p[3]);
  if (family == "truncated_normal" && p.size() == 4)
    return std::make_shared<TruncatedNormal>(p[0], p[1], p[2], p[3]);
  return nullptr;
}
}  // namespace

std::shared_ptr<const Distribution> parse_distribution(const std::string& field, const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos)
    throw InvalidArgument(field, text, kAllowed);
  const std::string family = text.substr(0, colon);
  const std::vector<double> p = parse_numbers(field, text, text.substr(colon + 1));
  try {
    if (auto distribution = make_distribution(family, p))
      return distribution;
  } catch (const InvalidArgument& error) {
    throw InvalidArgument(field, text, error.what());  // what the user typed first, then which parameter
  }
  throw InvalidArgument(field, text, kAllowed);
}

}  // namespace acda::uq
