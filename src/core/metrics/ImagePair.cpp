#include "dermis/metrics/ImagePair.h"

#include "dermis/base/Error.h"

namespace dermis::metrics {

void checkPair(const ImageF& reference, const ImageF& test, const char* what, int minChannels) {
    if (reference.width != test.width || reference.height != test.height)
        throw Error("{}: the images differ in size ({}x{} and {}x{})", what, reference.width,
                    reference.height, test.width, test.height);
    if (reference.channels != test.channels)
        throw Error("{}: the images differ in channel count ({} and {})", what, reference.channels,
                    test.channels);
    if (reference.width < 1 || reference.height < 1 || reference.channels < 1)
        throw Error("{}: the images are empty", what);
    if (reference.channels < minChannels)
        throw Error("{}: the images have {} channel(s); it needs {}", what, reference.channels,
                    minChannels);
}

}  // namespace dermis::metrics
