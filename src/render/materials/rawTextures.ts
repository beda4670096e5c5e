import type { Scene } from '@babylonjs/core/scene';
import { RawTexture } from '@babylonjs/core/Materials/Textures/rawTexture';
import { Texture } from '@babylonjs/core/Materials/Textures/texture';
import { Constants } from '@babylonjs/core/Engines/constants';
import type { TexturePixels } from './textures';
import { normalMap } from './textures';

/** Pixel arrays are pure and the same for every level: generate each once per page. */
const pixelCache = new Map<string, { pixels: TexturePixels; normals: Uint8Array }>();

export function cachedPixels(
  key: string,
  make: () => TexturePixels,
  bumpStrength: number,
): { pixels: TexturePixels; normals: Uint8Array } {
  let entry = pixelCache.get(key);
  if (!entry) {
    const pixels = make();
    const normals = normalMap(pixels.height, pixels.size, bumpStrength);
    // Heights are only needed for the normals: do not keep them for the page's lifetime.
    entry = { pixels: { ...pixels, height: new Float32Array(0) }, normals };
    pixelCache.set(key, entry);
  }
  return entry;
}

/** An RGBA8 texture with mipmaps that repeats (a plain upload: nothing compiles or fetches). */
export function rgbaTexture(scene: Scene, data: Uint8Array, size: number, name: string): RawTexture {
  const texture = RawTexture.CreateRGBATexture(
    data,
    size,
    size,
    scene,
    true,
    false,
    Texture.TRILINEAR_SAMPLINGMODE,
    Constants.TEXTURETYPE_UNSIGNED_BYTE,
  );
  texture.name = name;
  texture.wrapU = Texture.WRAP_ADDRESSMODE;
  texture.wrapV = Texture.WRAP_ADDRESSMODE;
  texture.anisotropicFilteringLevel = 4;
  return texture;
}
