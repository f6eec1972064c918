#include "ggcnn/fused_phase_heads.h"

#include <immintrin.h>

#include <algorithm>
#include <cstddef>

namespace ggcnn {

std::optional<FusedPhaseHeads> FusedPhaseHeads::make(const PolyphaseRewrite& r,
                                                     const ActivationLayout& pl, const Layer& heads,
                                                     bool allow_avx512, bool allow_avx2) {
  const int c = r.channels, s = r.stride;
  if (heads.kind != LayerKind::conv || heads.out_channels != 4 || heads.in_channels != c ||
      heads.stride != 1 || heads.dilation != 1 || heads.relu || c % 8 != 0 ||
      heads.weights.size() != static_cast<std::size_t>(4 * c * heads.kernel * heads.kernel) ||
      heads.bias.size() != 4) {
    return std::nullopt;
  }
  // Channels are read in runs of 16 (NHWC, nChw16c) or 8 (nChw8c, oneDNN's choice for
  // the phase conv where the CPU has AVX2 but not AVX-512).
  const bool nhwc = pl.block == pl.channels && pl.channels == c * s * s;
  const int run = nhwc ? (c % 16 == 0 ? 16 : 8) : pl.block;
  if ((run != 16 && run != 8) || c % run != 0) return std::nullopt;

  FusedPhaseHeads f;
  f.run_ = run;
  f.chunks_ = c / run;
  f.kernel_ = heads.kernel;
  f.pad_top_ = heads.pad_top;
  f.pad_left_ = heads.pad_left;
  f.t_h_ = r.y.output_size;
  f.t_w_ = r.x.output_size;
  f.out_h_ = f.t_h_ + heads.pad_top + heads.pad_bottom - heads.kernel + 1;
  f.out_w_ = f.t_w_ + heads.pad_left + heads.pad_right - heads.kernel + 1;
  if (f.out_h_ < 1 || f.out_w_ < 1) return std::nullopt;
  // offset(ch, y, x) is separable for ch = (py*s + px)*C + run*j in these layouts.
  f.chunk_stride_ = pl.offset(run, 0, 0);
  const std::size_t origin = pl.offset(0, 0, 0);
  f.row_base_.resize(static_cast<std::size_t>(f.t_h_));
  for (int ty = 0; ty < f.t_h_; ++ty) {
    f.row_base_[static_cast<std::size_t>(ty)] =
        pl.offset(r.source_channel(0, ty, 0) - ((0 + r.x.crop) % s) * c, r.source_row(ty), 0);
  }
  f.col_base_.resize(static_cast<std::size_t>(f.t_w_));
  for (int tx = 0; tx < f.t_w_; ++tx) {
    f.col_base_[static_cast<std::size_t>(tx)] =
        pl.offset(((tx + r.x.crop) % s) * c, 0, r.source_col(tx)) - origin;
  }
  const int k = heads.kernel;
  f.weights_.resize(static_cast<std::size_t>(k * k * c * 4));
  for (int dy = 0; dy < k; ++dy) {
    for (int dx = 0; dx < k; ++dx) {
      for (int ch = 0; ch < c; ++ch) {
        for (int h = 0; h < 4; ++h) {
          const std::size_t dst =
              ((static_cast<std::size_t>(dy * k + dx) * static_cast<std::size_t>(f.chunks_) +
                static_cast<std::size_t>(ch / run)) *
                   4 +
               static_cast<std::size_t>(h)) *
                  static_cast<std::size_t>(run) +
              static_cast<std::size_t>(ch % run);
          f.weights_[dst] =
              heads.weights[((static_cast<std::size_t>(h) * static_cast<std::size_t>(c) +
                              static_cast<std::size_t>(ch)) *
                                 static_cast<std::size_t>(k) +
                             static_cast<std::size_t>(dy)) *
                                static_cast<std::size_t>(k) +
                            static_cast<std::size_t>(dx)];
        }
      }
    }
  }
  for (int h = 0; h < 4; ++h) f.bias_[h] = heads.bias[static_cast<std::size_t>(h)];
#if defined(__x86_64__) || defined(__i386__)
  f.avx512_ = run == 16 && allow_avx512 && __builtin_cpu_supports("avx512f") &&
              __builtin_cpu_supports("avx512dq");
  f.avx2_ = allow_avx2 && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  (void)allow_avx512;
  (void)allow_avx2;
#endif
  return f;
}

const char* FusedPhaseHeads::kernel_name() const {
  return avx512_ ? "avx512" : avx2_ ? "avx2" : "generic";
}

void FusedPhaseHeads::run(const float* phases, float* out) const {
  if (avx512_) {
    run_avx512(phases, out);
  } else if (avx2_) {
    run_avx2(phases, out);
  } else {
    run_generic(phases, out);
  }
}

void FusedPhaseHeads::run_generic(const float* phases, float* out) const {
  const std::size_t plane = static_cast<std::size_t>(out_h_) * static_cast<std::size_t>(out_w_);
#pragma omp parallel for schedule(static)
  for (int y = 0; y < out_h_; ++y) {
    for (int x = 0; x < out_w_; ++x) pixel_generic(phases, out, plane, y, x);
  }
}

void FusedPhaseHeads::pixel_generic(const float* phases, float* out, std::size_t plane, int y,
                                    int x) const {
  const std::size_t run = static_cast<std::size_t>(run_);
  float acc[4] = {bias_[0], bias_[1], bias_[2], bias_[3]};
  for (int dy = 0; dy < kernel_; ++dy) {
    const int ty = y - pad_top_ + dy;
    if (ty < 0 || ty >= t_h_) continue;
    for (int dx = 0; dx < kernel_; ++dx) {
      const int tx = x - pad_left_ + dx;
      if (tx < 0 || tx >= t_w_) continue;
      const float* px = phases + row_base_[static_cast<std::size_t>(ty)] +
                        col_base_[static_cast<std::size_t>(tx)];
      const float* w = weights_.data() + static_cast<std::size_t>(dy * kernel_ + dx) *
                                             static_cast<std::size_t>(chunks_) * 4 * run;
      for (int j = 0; j < chunks_; ++j) {
        const float* v = px + static_cast<std::size_t>(j) * chunk_stride_;
        for (int h = 0; h < 4; ++h) {
          const float* wh =
              w + (static_cast<std::size_t>(j) * 4 + static_cast<std::size_t>(h)) * run;
          float sum = 0.0f;
          for (std::size_t i = 0; i < run; ++i) sum += wh[i] * v[i];
          acc[h] += sum;
        }
      }
    }
  }
  const std::size_t o =
      static_cast<std::size_t>(y) * static_cast<std::size_t>(out_w_) + static_cast<std::size_t>(x);
  for (int h = 0; h < 4; ++h) out[static_cast<std::size_t>(h) * plane + o] = acc[h];
}

#if defined(__x86_64__)
// GCC 12's AVX-512 intrinsics seed masked builtins with _mm512_undefined_ps(), which
// -W(maybe-)uninitialized reports once inlined here (GCC bug 105593): silence it for
// the intrinsic code only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#if !defined(__clang__)  // a GCC-only warning; clang (the fuzz build) has no such group
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
namespace {

// Sum of the 16 lanes (GCC 12's _mm512_reduce_add_ps trips -Wuninitialized).
__attribute__((target("avx512f,avx512dq"))) inline float hsum(__m512 a) {
  const __m256 s8 = _mm256_add_ps(_mm512_extractf32x8_ps(a, 0), _mm512_extractf32x8_ps(a, 1));
  __m128 s4 = _mm_add_ps(_mm256_extractf128_ps(s8, 0), _mm256_extractf128_ps(s8, 1));
  s4 = _mm_add_ps(s4, _mm_movehl_ps(s4, s4));
  s4 = _mm_add_ss(s4, _mm_shuffle_ps(s4, s4, 1));
  return _mm_cvtss_f32(s4);
}

// Sums of 16 vectors a[p*4 + h] (pixel p, head h): quarter h of the result holds head h
// for pixels 0..3.
__attribute__((target("avx512f,avx512dq"))) inline __m512 reduce16(const __m512* a) {
  __m512 b[8], c[4];
#pragma GCC unroll 8
  for (int k = 0; k < 8; ++k) {
    b[k] = _mm512_add_ps(_mm512_shuffle_f32x4(a[2 * k], a[2 * k + 1], 0x44),
                         _mm512_shuffle_f32x4(a[2 * k], a[2 * k + 1], 0xEE));
  }
#pragma GCC unroll 4
  for (int k = 0; k < 4; ++k) {
    c[k] = _mm512_add_ps(_mm512_shuffle_f32x4(b[2 * k], b[2 * k + 1], 0x88),
                         _mm512_shuffle_f32x4(b[2 * k], b[2 * k + 1], 0xDD));
  }
  const __m512 d0 =
      _mm512_add_ps(_mm512_shuffle_ps(c[0], c[1], 0x44), _mm512_shuffle_ps(c[0], c[1], 0xEE));
  const __m512 d1 =
      _mm512_add_ps(_mm512_shuffle_ps(c[2], c[3], 0x44), _mm512_shuffle_ps(c[2], c[3], 0xEE));
  return _mm512_add_ps(_mm512_shuffle_ps(d0, d1, 0x88), _mm512_shuffle_ps(d0, d1, 0xDD));
}

}  // namespace

__attribute__((target("avx512f,avx512dq"))) void FusedPhaseHeads::run_avx512(const float* phases,
                                                                             float* out) const {
  const std::size_t plane = static_cast<std::size_t>(out_h_) * static_cast<std::size_t>(out_w_);
  const std::size_t tap_floats = static_cast<std::size_t>(chunks_) * 64;
  const __m512 bias = _mm512_setr_ps(bias_[0], bias_[0], bias_[0], bias_[0], bias_[1], bias_[1],
                                     bias_[1], bias_[1], bias_[2], bias_[2], bias_[2], bias_[2],
                                     bias_[3], bias_[3], bias_[3], bias_[3]);
  // Output columns whose taps all lie inside the interleaved input: 4 at a time.
  const int x_begin = std::min(pad_left_, out_w_);
  const int x_end = std::max(x_begin, std::min(out_w_, t_w_ + pad_left_ - kernel_ + 1));
#pragma omp parallel for schedule(static)
  for (int y = 0; y < out_h_; ++y) {
    const bool rows_inside = y - pad_top_ >= 0 && y - pad_top_ + kernel_ <= t_h_;
    int x = 0;
    if (rows_inside) {
      for (x = x_begin; x + 4 <= x_end; x += 4) {
        __m512 acc[16];
#pragma GCC unroll 16
        for (int i = 0; i < 16; ++i) acc[i] = _mm512_setzero_ps();
        for (int dy = 0; dy < kernel_; ++dy) {
          const float* row = phases + row_base_[static_cast<std::size_t>(y - pad_top_ + dy)];
          for (int dx = 0; dx < kernel_; ++dx) {
            const std::size_t* cols = col_base_.data() + (x - pad_left_ + dx);
            const float* p0 = row + cols[0];
            const float* p1 = row + cols[1];
            const float* p2 = row + cols[2];
            const float* p3 = row + cols[3];
            const float* w =
                weights_.data() + static_cast<std::size_t>(dy * kernel_ + dx) * tap_floats;
            for (int j = 0; j < chunks_; ++j) {
              const std::size_t o = static_cast<std::size_t>(j) * chunk_stride_;
              const __m512 v0 = _mm512_loadu_ps(p0 + o), v1 = _mm512_loadu_ps(p1 + o),
                           v2 = _mm512_loadu_ps(p2 + o), v3 = _mm512_loadu_ps(p3 + o);
              const float* wj = w + static_cast<std::size_t>(j) * 64;
#pragma GCC unroll 4
              for (int h = 0; h < 4; ++h) {
                const __m512 wh = _mm512_loadu_ps(wj + 16 * h);
                acc[h] = _mm512_fmadd_ps(v0, wh, acc[h]);
                acc[4 + h] = _mm512_fmadd_ps(v1, wh, acc[4 + h]);
                acc[8 + h] = _mm512_fmadd_ps(v2, wh, acc[8 + h]);
                acc[12 + h] = _mm512_fmadd_ps(v3, wh, acc[12 + h]);
              }
            }
          }
        }
        const __m512 r = _mm512_add_ps(reduce16(acc), bias);
        float* o = out + static_cast<std::size_t>(y) * static_cast<std::size_t>(out_w_) +
                   static_cast<std::size_t>(x);
        _mm_storeu_ps(o, _mm512_extractf32x4_ps(r, 0));
        _mm_storeu_ps(o + plane, _mm512_extractf32x4_ps(r, 1));
        _mm_storeu_ps(o + 2 * plane, _mm512_extractf32x4_ps(r, 2));
        _mm_storeu_ps(o + 3 * plane, _mm512_extractf32x4_ps(r, 3));
      }
    }
    // Borders and leftovers, one pixel at a time with bounds checks.
    for (int xx = 0; xx < out_w_; ++xx) {
      if (rows_inside && xx >= x_begin && xx < x) continue;
      pixel_avx512(phases, out, plane, y, xx);
    }
  }
}

__attribute__((target("avx512f,avx512dq"))) void FusedPhaseHeads::pixel_avx512(const float* phases,
                                                                               float* out,
                                                                               std::size_t plane,
                                                                               int y, int x) const {
  const std::size_t tap_floats = static_cast<std::size_t>(chunks_) * 64;
  __m512 a0 = _mm512_setzero_ps(), a1 = _mm512_setzero_ps(), a2 = _mm512_setzero_ps(),
         a3 = _mm512_setzero_ps();
  for (int dy = 0; dy < kernel_; ++dy) {
    const int ty = y - pad_top_ + dy;
    if (ty < 0 || ty >= t_h_) continue;
    const float* row = phases + row_base_[static_cast<std::size_t>(ty)];
    for (int dx = 0; dx < kernel_; ++dx) {
      const int tx = x - pad_left_ + dx;
      if (tx < 0 || tx >= t_w_) continue;
      const float* px = row + col_base_[static_cast<std::size_t>(tx)];
      const float* w = weights_.data() + static_cast<std::size_t>(dy * kernel_ + dx) * tap_floats;
      for (int j = 0; j < chunks_; ++j) {
        const __m512 v = _mm512_loadu_ps(px + static_cast<std::size_t>(j) * chunk_stride_);
        const float* wj = w + static_cast<std::size_t>(j) * 64;
        a0 = _mm512_fmadd_ps(v, _mm512_loadu_ps(wj), a0);
        a1 = _mm512_fmadd_ps(v, _mm512_loadu_ps(wj + 16), a1);
        a2 = _mm512_fmadd_ps(v, _mm512_loadu_ps(wj + 32), a2);
        a3 = _mm512_fmadd_ps(v, _mm512_loadu_ps(wj + 48), a3);
      }
    }
  }
  const std::size_t o =
      static_cast<std::size_t>(y) * static_cast<std::size_t>(out_w_) + static_cast<std::size_t>(x);
  out[o] = hsum(a0) + bias_[0];
  out[plane + o] = hsum(a1) + bias_[1];
  out[2 * plane + o] = hsum(a2) + bias_[2];
  out[3 * plane + o] = hsum(a3) + bias_[3];
}
#pragma GCC diagnostic pop
#else
void FusedPhaseHeads::run_avx512(const float* phases, float* out) const {
  run_generic(phases, out);
}
void FusedPhaseHeads::pixel_avx512(const float*, float*, std::size_t, int, int) const {}
#endif

#if defined(__x86_64__)
namespace {

// Lane sums of a0..a3, in that order.
__attribute__((target("avx2,fma"))) inline __m128 sum4(__m256 a0, __m256 a1, __m256 a2, __m256 a3) {
  const __m256 h = _mm256_hadd_ps(_mm256_hadd_ps(a0, a1), _mm256_hadd_ps(a2, a3));
  return _mm_add_ps(_mm256_castps256_ps128(h), _mm256_extractf128_ps(h, 1));
}

}  // namespace

// Two output pixels x four heads = 8 accumulators (AVX2 has 16 vector registers), the
// channels in runs of Run (8 or 16, known at compile time so the loads unroll and the
// accumulators stay in registers); borders one pixel at a time on the generic path.
// One output row (the OpenMP loop lives in run_avx2: GCC does not carry a template's
// target attribute into the region it outlines).
template <int Run>
__attribute__((target("avx2,fma"))) void FusedPhaseHeads::row_avx2(const float* phases, float* out,
                                                                   int y) const {
  const std::size_t plane = static_cast<std::size_t>(out_h_) * static_cast<std::size_t>(out_w_);
  const std::size_t tap_floats = static_cast<std::size_t>(chunks_) * 4 * Run;
  const __m128 bias = _mm_setr_ps(bias_[0], bias_[1], bias_[2], bias_[3]);
  const int x_begin = std::min(pad_left_, out_w_);
  const int x_end = std::max(x_begin, std::min(out_w_, t_w_ + pad_left_ - kernel_ + 1));
  const bool rows_inside = y - pad_top_ >= 0 && y - pad_top_ + kernel_ <= t_h_;
  int x = 0;
  if (rows_inside) {
    for (x = x_begin; x + 2 <= x_end; x += 2) {
      __m256 a0 = _mm256_setzero_ps(), a1 = a0, a2 = a0, a3 = a0;  // pixel x, heads 0..3
      __m256 b0 = a0, b1 = a0, b2 = a0, b3 = a0;                   // pixel x + 1
      for (int dy = 0; dy < kernel_; ++dy) {
        const float* row = phases + row_base_[static_cast<std::size_t>(y - pad_top_ + dy)];
        for (int dx = 0; dx < kernel_; ++dx) {
          const std::size_t* cols = col_base_.data() + (x - pad_left_ + dx);
          const float* p0 = row + cols[0];
          const float* p1 = row + cols[1];
          const float* w =
              weights_.data() + static_cast<std::size_t>(dy * kernel_ + dx) * tap_floats;
          for (int j = 0; j < chunks_; ++j) {
            const std::size_t o = static_cast<std::size_t>(j) * chunk_stride_;
            const float* wj = w + static_cast<std::size_t>(j) * 4 * Run;
#pragma GCC unroll 2
            for (int r = 0; r < Run; r += 8) {
              const __m256 v0 = _mm256_loadu_ps(p0 + o + r), v1 = _mm256_loadu_ps(p1 + o + r);
              const __m256 w0 = _mm256_loadu_ps(wj + r), w1 = _mm256_loadu_ps(wj + Run + r),
                           w2 = _mm256_loadu_ps(wj + 2 * Run + r),
                           w3 = _mm256_loadu_ps(wj + 3 * Run + r);
              a0 = _mm256_fmadd_ps(v0, w0, a0);
              a1 = _mm256_fmadd_ps(v0, w1, a1);
              a2 = _mm256_fmadd_ps(v0, w2, a2);
              a3 = _mm256_fmadd_ps(v0, w3, a3);
              b0 = _mm256_fmadd_ps(v1, w0, b0);
              b1 = _mm256_fmadd_ps(v1, w1, b1);
              b2 = _mm256_fmadd_ps(v1, w2, b2);
              b3 = _mm256_fmadd_ps(v1, w3, b3);
            }
          }
        }
      }
      float r0[4], r1[4];
      _mm_storeu_ps(r0, _mm_add_ps(sum4(a0, a1, a2, a3), bias));
      _mm_storeu_ps(r1, _mm_add_ps(sum4(b0, b1, b2, b3), bias));
      const std::size_t o = static_cast<std::size_t>(y) * static_cast<std::size_t>(out_w_) +
                            static_cast<std::size_t>(x);
      for (std::size_t h = 0; h < 4; ++h) {
        out[h * plane + o] = r0[h];
        out[h * plane + o + 1] = r1[h];
      }
    }
  }
  for (int xx = 0; xx < out_w_; ++xx) {
    if (rows_inside && xx >= x_begin && xx < x) continue;
    pixel_generic(phases, out, plane, y, xx);
  }
}

__attribute__((target("avx2,fma"))) void FusedPhaseHeads::run_avx2(const float* phases,
                                                                   float* out) const {
#pragma omp parallel for schedule(static)
  for (int y = 0; y < out_h_; ++y) {
    if (run_ == 16) {
      row_avx2<16>(phases, out, y);
    } else {
      row_avx2<8>(phases, out, y);
    }
  }
}
#else
void FusedPhaseHeads::run_avx2(const float* phases, float* out) const { run_generic(phases, out); }
#endif

}  // namespace ggcnn
