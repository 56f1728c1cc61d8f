// OpenGL 4.x core entry points, linked from libOpenGL (glvnd): they dispatch to whichever
// context is current (the EGL one headless, GLFW's in the viewer), so no loader is needed.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
