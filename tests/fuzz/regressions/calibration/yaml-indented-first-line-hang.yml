           -matrix">
  <              -matrix">
  <         •