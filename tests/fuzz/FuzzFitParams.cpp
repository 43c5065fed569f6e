// The `dermis fit --params` file: dermis::tools::parseParamsText (src/tools/FitParams.cpp,
// the code FitCommand runs after reading the file).
#include <cstddef>
#include <cstdint>
#include <string>

#include "dermis/base/Error.h"
#include "dermis/tools/FitParams.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        (void)dermis::tools::parseParamsText(std::string(reinterpret_cast<const char*>(data), size),
                                             "params.json");
    } catch (const dermis::Error&) {
    }
    return 0;
}
