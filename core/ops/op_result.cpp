#include "core/ops/op_result.h"

namespace advol {

const char* to_string(OpRefusal r) {
  switch (r) {
    case OpRefusal::kNone: return "applied";
    case OpRefusal::kBadInput: return "bad input";
    case OpRefusal::kNoSuchElement: return "no such edge or face";
    case OpRefusal::kWrongConfiguration: return "wrong configuration";
    case OpRefusal::kWouldInvert: return "a new tet would not be positively oriented";
    case OpRefusal::kNotCoplanar: return "boundary faces are not coplanar";
    case OpRefusal::kWouldDuplicate: return "the new edge or face already exists";
  }
  return "unknown";
}

}  // namespace advol
