//! Freeing deep trees without deep recursion.
//!
//! An operator chain (`a + b + …` with thousands of terms) nests as deep as it is long, and
//! the compiler's drop glue recurses once per level: enough to overflow a host thread's small
//! stack. Tree types implement [`Operands`] and call [`drop_operands`] from `Drop`, which frees
//! a deep tree from a work list and leaves shallow ones to the ordinary drop.

/// A tree node whose operands (the children that chains nest through) can be taken out.
pub(crate) trait Operands: Sized {
    /// The node's operands, at most three.
    fn operands(&mut self) -> [Option<&mut Self>; 3];
    /// A childless node to leave in an operand's place.
    fn leaf(span_of: &Self) -> Self;
}

/// Detaches the operands of a node with grandchildren, and theirs, until none is left deep.
pub(crate) fn drop_operands<T: Operands>(node: &mut T) {
    let deep = node
        .operands()
        .into_iter()
        .flatten()
        .any(|c| c.operands().iter().any(Option::is_some));
    if !deep {
        return; // the ordinary drop recurses a level or two
    }
    let mut pending = Vec::new();
    detach(node, &mut pending);
    while let Some(mut n) = pending.pop() {
        detach(&mut n, &mut pending);
        // `n` is dropped here, childless.
    }
}

fn detach<T: Operands>(node: &mut T, pending: &mut Vec<T>) {
    for child in node.operands().into_iter().flatten() {
        let leaf = T::leaf(child);
        pending.push(std::mem::replace(child, leaf));
    }
}
