// The `dermis fit` parameters file (tools::parseParamsText): the fitparams fuzz target's
// inputs each parse or end in a dermis::Error.
#include <gtest/gtest.h>

#include "dermis/tools/FitParams.h"
#include "hostile/HostileSupport.h"

using namespace dermis;
namespace fs = std::filesystem;

using dermis::test::hostile::expectLoadsOrError;
using dermis::test::hostile::readFile;

TEST(FuzzRegression, FitParamsInputsParseOrThrowError) {
    expectLoadsOrError("fitparams", "params.json", [](const fs::path& p, size_t) {
        (void)tools::parseParamsText(readFile(p), "params.json");
    });
}
