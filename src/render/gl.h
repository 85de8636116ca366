// The only place gsbump includes the GL API: glad2's generated 4.5 core loader.
#pragma once
#include <glad/gl.h>
