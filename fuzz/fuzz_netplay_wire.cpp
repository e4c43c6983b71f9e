// The netplay wire format (include/traction/netplay/wire.hpp) on any bytes:
// every datagram from the network reaches decodeMessage first. It must
// refuse with a reason or decode; nothing else (a crash, an exception, a
// read past the end, an allocation the size field asks for). What it
// accepts is canonical: encoding the decoded message gives the same bytes
// back (no field is read loosely, nothing after the end is ignored), for
// any number of seats the match may have.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_common.hpp"
#include "traction/netplay/wire.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace traction::netplay;
    for (int seats : {1, 4, kMaxSeats}) {
        Message m;
        std::string why;
        const bool ok = decodeMessage(data, size, seats, m, why);
        if (!ok) {
            traction::fuzz::require(!why.empty());
            continue;
        }
        const std::vector<std::uint8_t> again = encodeMessage(m);
        traction::fuzz::require(again.size() == size && std::equal(again.begin(), again.end(), data));
        if (const Inputs* in = std::get_if<Inputs>(&m.payload)) {
            for (const InputBlock& b : in->blocks) {
                traction::fuzz::require(b.seat < seats && b.inputs.size() <= kMaxInputsPerBlock);
                for (const WireInput& w : b.inputs) traction::fuzz::require(quantize(expand(w)) == w);
            }
        }
    }
    return 0;
}
