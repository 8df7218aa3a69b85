// The 3-D view's palette, one place for the robot, world and overlay modules and the page's legend, so the
// legend's swatches always match what is drawn.

export const COLOR = {
  background: 0x20252b,
  link: 0x8c9db3,
  nearLimit: 0xff9a1f,
  atLimit: 0xe53935,
  worldBox: 0xc8a46e,
  plane: 0xc9ccd1,
  com: 0x3ddc6a,
  target: 0xff3df2,
  wrench: 0xffb020,
  support: 0x35c9e0,
  gridMajor: 0x5b6470,
  gridMinor: 0x363d46,
};
