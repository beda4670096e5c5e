export type Vec3 = [number, number, number];

export interface Box {
  min: Vec3;
  max: Vec3;
}
