//! Which column of a point table holds what: from the header's names when it has them
//! (`Point,North,East,Height`, `点号,编码,Y(东),X(北),H`, Trimble's `Name,Easting,Northing,
//! Elevation,Code`), in any order, else from the chosen column order.

use crate::points::{ColumnOrder, XyAxes};

/// What a column holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    Id,
    E,
    N,
    H,
    Code,
    /// A column the tool does not use (shown as ignored in the preview).
    Ignored,
}

impl Role {
    /// Its name in the preview.
    pub fn name(self) -> &'static str {
        match self {
            Role::Id => "id",
            Role::E => "E",
            Role::N => "N",
            Role::H => "H",
            Role::Code => "code",
            Role::Ignored => "ignored",
        }
    }
}

/// The columns of a table: the role of each, and where the id and E, N, H are.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    pub roles: Vec<Role>,
    pub id: Option<usize>,
    /// Columns of E, N and H.
    pub enh: [usize; 3],
    /// A header's bare X/Y was read with the X/Y setting.
    pub bare_xy: bool,
}

impl Layout {
    /// The layout without a header: `E N H` (or `N E H`) alone, or an id first; further
    /// columns ignored.
    pub fn by_order(fields: usize, order: ColumnOrder) -> Layout {
        let first = usize::from(fields >= 4);
        let [e, n] = match order {
            ColumnOrder::ENH => [first, first + 1],
            ColumnOrder::NEH => [first + 1, first],
        };
        let mut roles = vec![Role::Ignored; fields.max(3)];
        if first == 1 {
            roles[0] = Role::Id;
        }
        roles[e] = Role::E;
        roles[n] = Role::N;
        roles[first + 2] = Role::H;
        Layout {
            roles,
            id: (first == 1).then_some(0),
            enh: [e, n, first + 2],
            bare_xy: false,
        }
    }

    /// South CASS `.dat`: `point,code,E,N,H` (CASS writes Y, the easting, before X).
    pub fn cass() -> Layout {
        Layout {
            roles: vec![Role::Id, Role::Code, Role::E, Role::N, Role::H],
            id: Some(0),
            enh: [2, 3, 4],
            bare_xy: false,
        }
    }

    /// The layout a header names, when it names E, N and H (each once); `None` when it
    /// does not (the column order then applies).
    pub fn from_header(names: &[&str], xy: XyAxes) -> Option<Layout> {
        let mut roles = Vec::with_capacity(names.len());
        let mut bare_xy = false;
        for name in names {
            let (role, bare) = role_of(name, xy);
            bare_xy |= bare;
            roles.push(role);
        }
        let find = |r: Role| {
            let mut at = roles
                .iter()
                .enumerate()
                .filter(|(_, x)| **x == r)
                .map(|(i, _)| i);
            let first = at.next()?;
            at.next().is_none().then_some(first)
        };
        let enh = [find(Role::E)?, find(Role::N)?, find(Role::H)?];
        let id = roles.iter().position(|r| *r == Role::Id);
        Some(Layout {
            roles,
            id,
            enh,
            bare_xy,
        })
    }
}

/// The role a header name gives its column, and whether it was a bare `X`/`Y`.
fn role_of(name: &str, xy: XyAxes) -> (Role, bool) {
    // (ASCII case only: Unicode case tables would add ~20 KB to the wasm for nothing a
    // header needs.)
    let n = name.trim().to_ascii_lowercase();
    // Chinese names say the axis in a character: 东 east, 北 north, 高 height.
    if n.contains('东') {
        return (Role::E, false);
    }
    if n.contains('北') {
        return (Role::N, false);
    }
    if n.contains('高') {
        return (Role::H, false);
    }
    if ["点号", "点名", "点", "点位"].contains(&n.as_str()) {
        return (Role::Id, false);
    }
    if n.contains("编码") || n.contains("代码") {
        return (Role::Code, false);
    }
    // Units in brackets are dropped: "E (m)", "Easting[m]".
    let bare = n
        .split(['(', '[', '（'])
        .next()
        .unwrap_or("")
        .trim()
        .trim_end_matches('.');
    let role = match bare {
        "point" | "point id" | "pointid" | "point name" | "name" | "pt" | "pt id" | "id" | "no"
        | "number" | "station" | "stn" => Role::Id,
        "e" | "east" | "easting" | "eastings" | "e coord" => Role::E,
        "n" | "north" | "northing" | "northings" | "n coord" => Role::N,
        "h" | "height" | "elevation" | "elev" | "z" | "rl" | "level" | "alt" | "altitude" => {
            Role::H
        }
        "code" | "desc" | "description" | "feature" | "attribute" => Role::Code,
        "x" => {
            return (
                match xy {
                    XyAxes::XNorth => Role::N,
                    XyAxes::XEast => Role::E,
                },
                true,
            )
        }
        "y" => {
            return (
                match xy {
                    XyAxes::XNorth => Role::E,
                    XyAxes::XEast => Role::N,
                },
                true,
            )
        }
        _ => Role::Ignored,
    };
    (role, false)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn roles(header: &str, xy: XyAxes) -> Option<Vec<&'static str>> {
        let names: Vec<&str> = header.split(',').collect();
        Layout::from_header(&names, xy).map(|l| l.roles.iter().map(|r| r.name()).collect())
    }

    #[test]
    fn headers_in_english_and_chinese_in_any_order() {
        assert_eq!(
            roles("Point,North,East,Height", XyAxes::XNorth).unwrap(),
            ["id", "N", "E", "H"]
        );
        assert_eq!(
            roles("Name,Easting,Northing,Elevation,Code", XyAxes::XNorth).unwrap(),
            ["id", "E", "N", "H", "code"]
        );
        assert_eq!(
            roles("点号,编码,Y(东),X(北),H", XyAxes::XNorth).unwrap(),
            ["id", "code", "E", "N", "H"]
        );
        assert_eq!(
            roles("点名,北坐标,东坐标,高程,备注", XyAxes::XEast).unwrap(),
            ["id", "N", "E", "H", "ignored"]
        );
        assert_eq!(
            roles("Pt,E (m),N (m),Z (m),Temp", XyAxes::XNorth).unwrap(),
            ["id", "E", "N", "H", "ignored"]
        );
    }

    #[test]
    fn bare_x_and_y_follow_the_setting_and_say_so() {
        let l = Layout::from_header(&["Pt", "X", "Y", "Z"], XyAxes::XNorth).unwrap();
        assert_eq!(l.enh, [2, 1, 3]);
        assert!(l.bare_xy);
        let l = Layout::from_header(&["Pt", "X", "Y", "Z"], XyAxes::XEast).unwrap();
        assert_eq!(l.enh, [1, 2, 3]);
    }

    #[test]
    fn a_header_without_e_n_and_h_each_once_gives_no_layout() {
        assert_eq!(roles("Point,Foo,Bar,Baz", XyAxes::XNorth), None);
        assert_eq!(roles("Point,E,E,H", XyAxes::XNorth), None);
        assert_eq!(roles("Point,E,N", XyAxes::XNorth), None);
    }

    #[test]
    fn the_order_setting_without_a_header() {
        assert_eq!(Layout::by_order(4, ColumnOrder::ENH).enh, [1, 2, 3]);
        assert_eq!(Layout::by_order(5, ColumnOrder::NEH).enh, [2, 1, 3]);
        assert_eq!(Layout::by_order(3, ColumnOrder::ENH).id, None);
    }
}
