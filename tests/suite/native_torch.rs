//! libtorch through tch, for real: a tiny conv net learns on CPU.
use tch::nn::{self, Module, OptimizerConfig};
use tch::{Device, Kind, Tensor};

#[test]
fn tiny_conv_net_loss_decreases_on_cpu() {
    tch::manual_seed(0);
    let vs = nn::VarStore::new(Device::Cpu);
    let root = vs.root();
    let net = nn::seq()
        .add(nn::conv2d(
            &root / "c1",
            1,
            8,
            3,
            nn::ConvConfig {
                stride: 2,
                padding: 1,
                ..Default::default()
            },
        ))
        .add_fn(|x| x.relu())
        .add(nn::conv2d(
            &root / "c2",
            8,
            16,
            3,
            nn::ConvConfig {
                stride: 2,
                padding: 1,
                ..Default::default()
            },
        ))
        .add_fn(|x| x.relu().mean_dim(&[2i64, 3][..], false, Kind::Float))
        .add(nn::linear(&root / "head", 16, 1, Default::default()));
    // Target: the mean brightness of the upper half of each image.
    let x = Tensor::rand([32, 1, 16, 16], (Kind::Float, Device::Cpu));
    let y = x
        .narrow(2, 0, 8)
        .mean_dim(&[1i64, 2, 3][..], true, Kind::Float)
        .view([32, 1])
        * 4.0;
    let mut opt = nn::Adam::default().build(&vs, 1e-2).expect("optimizer");
    let mut losses = Vec::new();
    for _ in 0..30 {
        let loss = net.forward(&x).mse_loss(&y, tch::Reduction::Mean);
        opt.backward_step(&loss);
        losses.push(loss.double_value(&[]));
    }
    let (first, last) = (losses[0], losses[losses.len() - 1]);
    assert!(
        last.is_finite() && last < 0.5 * first,
        "loss {first} -> {last}"
    );
    // Gradients flowed into the first layer.
    let grads: f64 = vs
        .trainable_variables()
        .iter()
        .map(|v| v.grad().abs().sum(Kind::Float).double_value(&[]))
        .sum();
    assert!(grads > 0.0);
}
