//! A table cut into runs of alike elements ([`Blocks`]): what a standard with arrays (FMI 3.0)
//! shows as one variable each.
use super::Variable;

/// A run of a table that a standard with arrays (FMI 3.0) shows as one variable: `name[1]` to
/// `name[n]` at consecutive value references, alike in all but the index and the start value
/// (causality, variability, type, unit, description, range). Every other variable is a block
/// of its own (`array == false`). A vector whose elements have different units (a pose in m
/// and rad) is not an array: an array has one unit.
#[derive(Clone, Debug, PartialEq)]
pub struct Block {
    /// The array's name (`u` for `u[1]`..`u[8]`), or the variable's.
    pub name: String,
    /// The value reference of the first element.
    pub first: u32,
    /// The number of elements (1 for a scalar).
    pub len: u32,
    /// Whether the block is an array (even one of length 1 would be).
    pub array: bool,
}

impl Block {
    /// The value references of the elements, in order.
    pub fn elements(&self) -> std::ops::Range<u32> {
        self.first..self.first + self.len
    }
}

/// A table cut into [`Block`]s, with the block that starts at each value reference.
#[derive(Clone, Debug, Default)]
pub struct Blocks {
    list: Vec<Block>,
    starting_at: Vec<Option<u32>>,
}

/// `name[i]` split into `name` and `i`.
fn indexed(name: &str) -> Option<(&str, u32)> {
    let (base, rest) = name.split_once('[')?;
    let i = rest.strip_suffix(']')?.parse().ok()?;
    Some((base, i))
}

/// Whether `b` can follow `a` in one array (all but name and start alike).
fn alike(a: &Variable, b: &Variable) -> bool {
    a.causality == b.causality
        && a.variability == b.variability
        && a.start.type_name() == b.start.type_name()
        && a.unit == b.unit
        && a.description == b.description
        && a.min == b.min
        && a.max == b.max
}

impl Blocks {
    /// The blocks of a table, in table order.
    pub fn new(vars: &[Variable]) -> Self {
        let mut list: Vec<Block> = Vec::new();
        let mut i = 0;
        while i < vars.len() {
            // The whole run `name[1]`, `name[2]`, ...; an array only if all of it is alike.
            let mut len = 1;
            if let Some((base, 1)) = indexed(&vars[i].name) {
                while i + len < vars.len()
                    && indexed(&vars[i + len].name) == Some((base, len as u32 + 1))
                {
                    len += 1;
                }
            }
            if !vars[i..i + len].iter().all(|v| alike(&vars[i], v)) {
                len = 1;
            }
            let array = len > 1;
            let name = match indexed(&vars[i].name) {
                Some((base, _)) if array => base.to_string(),
                _ => vars[i].name.clone(),
            };
            list.push(Block {
                name,
                first: vars[i].vr,
                len: len as u32,
                array,
            });
            i += len;
        }
        let mut starting_at = vec![None; vars.len()];
        for (k, b) in list.iter().enumerate() {
            starting_at[b.first as usize] = Some(k as u32);
        }
        Self { list, starting_at }
    }

    /// Every block, in table order.
    pub fn iter(&self) -> impl Iterator<Item = &Block> {
        self.list.iter()
    }

    /// The block whose first element is `vr` (its value reference as an array variable).
    pub fn starting_at(&self, vr: u32) -> Option<&Block> {
        let k = (*self.starting_at.get(vr as usize)?)?;
        self.list.get(k as usize)
    }

    /// The block that holds element `vr`.
    pub fn holding(&self, vr: u32) -> Option<&Block> {
        self.list.iter().find(|b| b.elements().contains(&vr))
    }
}
