/*---------------------------------------------------------------------------*\
    CFD-CPM: cpmFaultReport (see cpmFaultReport.H).
\*---------------------------------------------------------------------------*/
#include "cpmFaultReport.H"

#include <csignal>
#include <cstdio>
#include <cstring>
#include <unistd.h>

namespace
{
struct sigaction previous;
bool installed = false;
int rank = 0;
const char* volatile phase = "start-up";
char timeText[96] = "";

void report(int sig, siginfo_t* info, void* context)
{
    char message[512];
    // snprintf is not on POSIX's async-signal-safe list; copying is: build
    // the line from fixed pieces
    message[0] = '\0';
    const char* parts[] =
    {
        "\n--> cpmFoam: floating-point exception (a NaN or Inf was produced) on rank ", nullptr,
        ", ", timeText, ", in ", phase,
        ". Everything written before is complete; Allrun --resume goes on from the newest complete restart pair.\n"
    };
    char rankText[16];
    {
        int r = rank, k = 0;
        char digits[16];
        do { digits[k++] = char('0' + r % 10); r /= 10; } while (r > 0 && k < 15);
        for (int j = 0; j < k; ++j) rankText[j] = digits[k - 1 - j];
        rankText[k] = '\0';
    }
    parts[1] = rankText;
    std::size_t used = 0;
    for (const char* p : parts)
    {
        const std::size_t n = std::strlen(p);
        if (used + n >= sizeof message) break;
        std::memcpy(message + used, p, n);
        used += n;
    }
    if (write(STDERR_FILENO, message, used) < 0) {}
    // OpenFOAM's handler (stack trace, then the default action)
    if (previous.sa_flags & SA_SIGINFO)
    {
        if (previous.sa_sigaction) previous.sa_sigaction(sig, info, context);
    }
    else if (previous.sa_handler != SIG_DFL && previous.sa_handler != SIG_IGN)
    {
        previous.sa_handler(sig);
    }
    signal(sig, SIG_DFL);
    raise(sig);
}
}


void Foam::cpmFaultReport::install(int r)
{
    if (installed) return;
    rank = r;
    struct sigaction action;
    std::memset(&action, 0, sizeof action);
    action.sa_sigaction = report;
    action.sa_flags = SA_SIGINFO;
    sigemptyset(&action.sa_mask);
    installed = sigaction(SIGFPE, &action, &previous) == 0;
}


void Foam::cpmFaultReport::setPhase(const char* p)
{
    phase = p;
}


void Foam::cpmFaultReport::setTime(double t, std::int64_t particleStep)
{
    std::snprintf(timeText, sizeof timeText, "time step to t = %.10g s, particle step %lld", t,
                  static_cast<long long>(particleStep));
}
