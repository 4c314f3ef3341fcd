#include "render/gl_program.hpp"

#include <stdexcept>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

namespace tinydem::render {

namespace {

std::string info_log(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program) glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
  if (is_program) glGetProgramInfoLog(object, length, nullptr, log.data());
  else glGetShaderInfoLog(object, length, nullptr, log.data());
  return log.data();
}

GLuint compile(const char* name, GLenum type, const std::string& source) {
  const GLuint shader = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string log = info_log(shader, false);
    glDeleteShader(shader);
    throw std::runtime_error(std::string("shader ") + name + (type == GL_VERTEX_SHADER ? " (vertex)" : " (fragment)") +
                             ": " + log);
  }
  return shader;
}

}  // namespace

GLuint link_program(const char* name, const std::string& vertex_source, const std::string& fragment_source) {
  const GLuint vs = compile(name, GL_VERTEX_SHADER, vertex_source);
  const GLuint fs = compile(name, GL_FRAGMENT_SHADER, fragment_source);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    const std::string log = info_log(program, true);
    glDeleteProgram(program);
    throw std::runtime_error(std::string("shader program ") + name + ": " + log);
  }
  return program;
}

void set_uniform(GLuint p, const char* name, const glm::mat4& m) {
  glUniformMatrix4fv(glGetUniformLocation(p, name), 1, GL_FALSE, glm::value_ptr(m));
}
void set_uniform(GLuint p, const char* name, const glm::mat3& m) {
  glUniformMatrix3fv(glGetUniformLocation(p, name), 1, GL_FALSE, glm::value_ptr(m));
}
void set_uniform(GLuint p, const char* name, const glm::vec3& v) {
  glUniform3fv(glGetUniformLocation(p, name), 1, glm::value_ptr(v));
}
void set_uniform(GLuint p, const char* name, const glm::vec2& v) {
  glUniform2fv(glGetUniformLocation(p, name), 1, glm::value_ptr(v));
}
void set_uniform(GLuint p, const char* name, float x) { glUniform1f(glGetUniformLocation(p, name), x); }
void set_uniform(GLuint p, const char* name, int x) { glUniform1i(glGetUniformLocation(p, name), x); }

void check_gl(const char* what) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) throw std::runtime_error(std::string("OpenGL error ") + std::to_string(e) + " in " + what);
}

}  // namespace tinydem::render
