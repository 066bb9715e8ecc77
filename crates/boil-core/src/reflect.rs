//! Wall reflection by the method of images. PLACEHOLDER: being written.
