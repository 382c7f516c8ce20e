world: &w
  inner: [*w]
