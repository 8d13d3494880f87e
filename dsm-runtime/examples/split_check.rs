//! Splitting every element in two must not change the exact response (a self-consistency
//! probe of the kernels on short elements).
use dsm_runtime::unbalance_response;
use dsm_runtime::Rotor;

fn split(r: &Rotor) -> Rotor {
    let mut s = r.clone().into_parts();
    s.elements = r
        .elements()
        .iter()
        .flat_map(|e| {
            let mut h = *e;
            h.length = e.length / 2.0;
            [h, h]
        })
        .collect();
    for d in &mut s.disks {
        d.node *= 2;
    }
    for b in &mut s.bearings {
        b.node *= 2;
    }
    for p in &mut s.supports {
        p.node *= 2;
    }
    for u in &mut s.unbalances {
        u.node *= 2;
    }
    s.build().unwrap()
}

fn main() {
    let path = std::env::args().nth(1).unwrap();
    let node: usize = std::env::args().nth(2).unwrap().parse().unwrap();
    let r = Rotor::from_file(&path).unwrap();
    let s = split(&r);
    for w in [0.5, 120.0, 500.0, 1380.0, 1460.0, 2094.395, 3000.0] {
        let a = unbalance_response(&r, w).unwrap();
        let b = unbalance_response(&s, w).unwrap();
        let (oa, ob) = (a.nodes[node].orbit(), b.nodes[2 * node].orbit());
        println!(
            "{w:9.3}: a {:.15e} vs {:.15e} rel {:.1e}; residual {:.1e} {:.1e}",
            oa.major,
            ob.major,
            (oa.major - ob.major).abs() / oa.major,
            a.residual,
            b.residual
        );
    }
}
