// orbgpu_pack_pgm IN_DIR OUT_DIR: decodes every .jpg/.png of IN_DIR with
// cv::imread(IMREAD_GRAYSCALE) and writes <stem>.pgm to OUT_DIR, so test and benchmark binaries
// without image codecs (the GPU bundle) read exactly the pixels the golden dumps were made from.
#include <dirent.h>

#include <cstdio>
#include <fstream>
#include <string>

#include <opencv2/imgcodecs.hpp>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: orbgpu_pack_pgm IN_DIR OUT_DIR\n");
    return 2;
  }
  const std::string in = argv[1], out = argv[2];
  DIR* d = ::opendir(in.c_str());
  if (!d) {
    std::fprintf(stderr, "orbgpu_pack_pgm: cannot open %s\n", in.c_str());
    return 2;
  }
  int n = 0;
  while (const dirent* e = ::readdir(d)) {
    const std::string f = e->d_name;
    const size_t dot = f.rfind('.');
    if (dot == std::string::npos) continue;
    const std::string ext = f.substr(dot);
    if (ext != ".jpg" && ext != ".png") continue;
    const cv::Mat img = cv::imread(in + "/" + f, cv::IMREAD_GRAYSCALE);
    if (img.empty()) continue;
    std::ofstream os(out + "/" + f.substr(0, dot) + ".pgm", std::ios::binary);
    os << "P5\n" << img.cols << " " << img.rows << "\n255\n";
    for (int y = 0; y < img.rows; ++y) os.write(reinterpret_cast<const char*>(img.ptr(y)), img.cols);
    ++n;
  }
  ::closedir(d);
  std::printf("orbgpu_pack_pgm: wrote %d images\n", n);
  return n > 0 ? 0 : 1;
}
