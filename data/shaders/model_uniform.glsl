// The model matrix of a mesh drawn once: a uniform the renderer sets per draw.
uniform mat4 u_model;
