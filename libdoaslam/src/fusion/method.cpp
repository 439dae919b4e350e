// SPDX-License-Identifier: MIT
// Copyright (c) doaslam authors
#include "doaslam/fusion/method.hpp"

#include <string_view>

#include "doaslam/error.hpp"

namespace doaslam {

namespace {

struct Base {
  const char* name;
  MaskSource mask;
};
constexpr std::string_view kConfirmed = "+confirmed";
constexpr Base kBases[] = {{"vo", MaskSource::kNone},
                           {"vo+doa", MaskSource::kFixedZones},
                           {"doaslam", MaskSource::kAdaptiveZones},
                           {"doaslam+depth", MaskSource::kDepthZones},
                           {"vo+oracle", MaskSource::kOracle}};

std::string Known() {
  return "vo, vo+doa, doaslam, doaslam+depth, vo+oracle; masked methods take '+confirmed', zone "
         "methods ':<doa method>' (dprtf, srp-phat, gcc-phat, music, normmusic), e.g. "
         "doaslam+confirmed, vo+doa:srp-phat";
}

}  // namespace

bool MethodSpec::UsesDoa() const {
  return mask == MaskSource::kFixedZones || mask == MaskSource::kAdaptiveZones ||
         mask == MaskSource::kDepthZones;
}

std::string MethodSpec::Name() const {
  std::string name;
  for (const auto& b : kBases) {
    if (b.mask == mask) name = b.name;
  }
  if (confirmed && mask != MaskSource::kNone) name += kConfirmed;
  if (UsesDoa() && doa != DoaMethod::kDprtf) name += ":" + ToString(doa);
  return name;
}

MethodSpec ParseMethod(const std::string& name) {
  const auto colon = name.find(':');
  std::string base = name.substr(0, colon);
  const bool confirmed = base.ends_with(kConfirmed);
  if (confirmed) base.resize(base.size() - kConfirmed.size());
  for (const auto& b : kBases) {
    if (base != b.name) continue;
    MethodSpec spec{.mask = b.mask, .confirmed = confirmed};
    if (confirmed && spec.mask == MaskSource::kNone) {
      throw InputError("method '" + name + "': '" + base + "' has no mask for '+confirmed'");
    }
    if (colon != std::string::npos) {
      if (!spec.UsesDoa()) {
        throw InputError("method '" + name + "': '" + base + "' uses no DOA localiser");
      }
      try {
        spec.doa = ParseDoaMethod(name.substr(colon + 1));
      } catch (const InputError&) {
        throw InputError("method '" + name + "': unknown DOA localiser '" + name.substr(colon + 1) +
                         "' (known: " + Known() + ")");
      }
    }
    return spec;
  }
  throw InputError("unknown method '" + name + "' (known: " + Known() + ")");
}

std::vector<MethodSpec> DefaultMethods() {
  return {{MaskSource::kNone},
          {MaskSource::kFixedZones},
          {MaskSource::kAdaptiveZones},
          {MaskSource::kDepthZones},
          {MaskSource::kOracle},
          {MaskSource::kFixedZones, DoaMethod::kSrpPhat},
          {MaskSource::kFixedZones, DoaMethod::kMusic}};
}

}  // namespace doaslam
