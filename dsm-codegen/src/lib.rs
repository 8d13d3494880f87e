//! `dsm-codegen`: the build-time generator of the dynamic stiffness kernels.
