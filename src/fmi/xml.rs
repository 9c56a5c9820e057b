//! modelDescription.xml fragments (to do).
