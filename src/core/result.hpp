#pragma once
// Result, Status and Error are part of the public API (include/emotionize/result.hpp), so the
// library's functions hand back the very values the modules make; this name keeps every
// module's include as it was.

#include <emotionize/result.hpp>
