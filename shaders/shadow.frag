#version 430 core
// pilsim shadow pass: only the depth buffer is written
void main() {}
