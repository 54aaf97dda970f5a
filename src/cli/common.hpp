// What every subcommand shares, one header for the pieces: the option groups, the configuration
// grammar, the record sink and the stream driver.
#pragma once

#include "common_options.hpp"
#include "configuration.hpp"
#include "record_sink.hpp"
#include "stream.hpp"
#include "target_options.hpp"
