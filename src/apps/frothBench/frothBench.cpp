#include <froth/PowerDiagram.h>
#include <froth/RandomFoam.h>
#include <cstdio>
#include <cstdlib>
int main(int argc, char** argv)
{
    std::size_t n = argc > 1 ? std::atol(argv[1]) : 1000;
    froth::RandomFoam f = froth::makeRandomFoam(n, 1, 10.0, argc > 2 ? std::atof(argv[2]) : 0.8, argc > 3 ? std::atof(argv[3]) : 0.35);
    froth::PowerDiagram pd;
    pd.build(n, f.x.data(), f.y.data(), f.z.data(), f.r.data());
    pd.computeContactsAndVolumes();
    pd.computeFilmAreas();
    double v = 0; for (double x : pd.volumes()) v += x;
    std::printf("dim %d hidden %zu contacts %zu weak %zu vol %g box %g\n", pd.dimension(), pd.hidden().size(), pd.contacts().size(), pd.weakNeighbours().size(), v, f.side*f.side*f.side);
}
