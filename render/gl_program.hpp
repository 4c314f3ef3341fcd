// Shader programs and small helpers for GL objects.
#pragma once
#include <GL/glcorearb.h>

#include <string>

#include <glm/glm.hpp>

namespace tinydem::render {

// Compiles and links; throws std::runtime_error with the driver's log.
GLuint link_program(const char* name, const std::string& vertex_source, const std::string& fragment_source);

// Uniform setters by name (a missing uniform is ignored, as GL does).
void set_uniform(GLuint program, const char* name, const glm::mat4& m);
void set_uniform(GLuint program, const char* name, const glm::mat3& m);
void set_uniform(GLuint program, const char* name, const glm::vec3& v);
void set_uniform(GLuint program, const char* name, const glm::vec2& v);
void set_uniform(GLuint program, const char* name, float x);
void set_uniform(GLuint program, const char* name, int x);

// Throws std::runtime_error naming what when glGetError reports an error.
void check_gl(const char* what);

}  // namespace tinydem::render
