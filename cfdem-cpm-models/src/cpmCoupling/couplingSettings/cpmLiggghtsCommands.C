/*---------------------------------------------------------------------------*\
    CFD-CPM: cpmLiggghtsCommands (see cpmLiggghtsCommands.H).
\*---------------------------------------------------------------------------*/
#include "cpmLiggghtsCommands.H"
#include "dataExchangeModel.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "Switch.H"

Foam::cpmLiggghtsCommands::cpmLiggghtsCommands(const Time& time)
{
    const fileName source(time.constant()/"liggghtsCommands");
    const fileName absolute(time.rootPath()/time.globalCaseName()/source);   // the case's, on every rank
    if (!isFile(absolute)) return;
    IFstream is(absolute);
    const dictionary dict(is);
    for (const word& model : dict.get<wordList>("liggghtsCommandModels"))
    {
        if (model == "runLiggghts") continue;   // every coupling step runs the particle steps
        if (model == "writeLiggghts")
        {
            write_ = true;
            continue;
        }
        FatalIOErrorInFunction(dict)
            << "liggghtsCommandModels: " << model << ": cpmFoam runs the particle steps (runLiggghts) and writes"
            << " LIGGGHTS' restart (writeLiggghts); put other LIGGGHTS commands in the script"
            << " (docs/cfdem-keywords.md)" << exit(FatalIOError);
    }
    Info<< "cpmLiggghtsCommands: " << source.c_str() << ": runLiggghts (every coupling step)";
    if (!write_)
    {
        Info<< endl;
        return;
    }
    const dictionary props(dict.subOrEmptyDict("writeLiggghtsProps"));
    const wordList valid{"writeLastOnly", "writeEvery", "path", "writeName", "overwrite", "verbose"};
    for (const entry& e : props)
    {
        const keyType& key = e.keyword();
        if (key == "writeLast")
        {
            FatalIOErrorInFunction(props)
                << "writeLiggghtsProps: writeLast is CFDEM's old name, which CFDEM refuses too: use writeLastOnly"
                << exit(FatalIOError);
        }
        if (key.isPattern())
        {
            // read through the dictionary's own lookups below; it must stand for a valid key
            bool matches = false;
            for (const word& k : valid) matches = matches || key.match(k);
            if (matches) continue;
            FatalIOErrorInFunction(props)
                << "writeLiggghtsProps: regular-expression key " << key << " matches none of " << valid
                << exit(FatalIOError);
        }
        if (!valid.found(key))
        {
            FatalIOErrorInFunction(props)
                << "writeLiggghtsProps: unknown keyword " << key << "; valid: " << valid << exit(FatalIOError);
        }
    }
    // CFDEM's defaults (its writeLiggghts.C, release 2025-07-03)
    writeLastOnly_ = props.lookupOrDefault<Switch>("writeLastOnly", false);
    writeEvery_ = props.lookupOrDefault<label>("writeEvery", 1);
    overwrite_ = props.lookupOrDefault<Switch>("overwrite", false);
    path_ = props.lookupOrDefault<fileName>("path", "../DEM");
    name_ = props.lookupOrDefault<fileName>("writeName", "liggghts.restartCFDEM");
    if (writeEvery_ < 1)
    {
        FatalIOErrorInFunction(props) << "writeLiggghtsProps: writeEvery must be 1 or more" << exit(FatalIOError);
    }
    Info<< ", writeLiggghts: LIGGGHTS' restart " << (path_/name_).c_str() << (overwrite_ ? "" : "_<time>");
    if (writeLastOnly_) Info<< " at the end of the run" << endl;
    else if (writeEvery_ > 1) Info<< " at every " << writeEvery_ << "th write time" << endl;
    else Info<< " at every write time" << endl;
}


Foam::fileName Foam::cpmLiggghtsCommands::file(const Time& time) const
{
    fileName dir(path_);
    dir.expand();
    if (!dir.isAbsolute()) dir = time.rootPath()/time.globalCaseName()/dir;
    return dir/(overwrite_ ? name_ : fileName(name_ + "_" + time.timeName()));
}


void Foam::cpmLiggghtsCommands::afterWrite(const Time& time, dataExchangeModel& exchange, bool end)
{
    if (!write_) return;
    if (writeLastOnly_ && !end) return;
    if (!writeLastOnly_ && writes_++ % writeEvery_ != 0) return;   // every writeEvery-th write time, the first included
    const fileName restart(file(time));
    if (Pstream::master()) mkDir(restart.path());
    exchange.writeRestart(restart);
    Info<< "cpmLiggghtsCommands: writeLiggghts: " << restart.c_str() << " at t = " << time.timeName() << " s" << endl;
}
