//! Native nodes (in progress).
