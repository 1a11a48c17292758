//! Python bindings (completed by the Python package issue).
