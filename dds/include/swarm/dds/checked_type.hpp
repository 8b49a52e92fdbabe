// The type support registered for every topic: the generated one, except that a sample
// whose bytes make Fast CDR throw (for instance a non-zero first encapsulation byte, which
// throws BadParamException; the generated code catches only NotEnoughMemoryException) is
// refused (deserialize returns false) instead of throwing out of take_next_sample into a
// listener on a Fast DDS thread, where it would end the process. tests/fuzz/fuzz_dds.cpp
// feeds random bytes through this same class.
#pragma once

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>

namespace swarm::dds {

template <typename Generated>
class CheckedType : public Generated {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return Generated::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
  }
};

}  // namespace swarm::dds
