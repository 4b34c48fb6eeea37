// The page templates, checked in as libview/*_template.html and embedded at build time
// (libview/embed.cmake writes them into a generated source as NUL-terminated arrays).
#pragma once

namespace stormer::view {

extern const char kReplayTemplate[];  // replay_template.html
extern const char kIndexTemplate[];   // index_template.html

}  // namespace stormer::view
