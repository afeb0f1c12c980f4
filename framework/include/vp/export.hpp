#pragma once
// SDK classes keep default visibility even in plugins built with -fvisibility=hidden, so their
// vtables and type_info have one definition, in libvpipe, shared by the host and every plugin.
#define VP_API __attribute__((visibility("default")))
