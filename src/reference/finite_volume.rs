//! Fine-grid Eulerian finite-volume reference solver. (Stub: being written.)
