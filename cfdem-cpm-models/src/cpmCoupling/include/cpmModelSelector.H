/*---------------------------------------------------------------------------*\
    CFD-CPM: the selector shared by the coupling's model families.

    Looks up couplingDict's <key> (default defaultName) in Model's run-time
    selection table; an unknown name is a fatal IO error that lists the
    valid ones (OpenFOAM's FatalIOErrorInLookup).
\*---------------------------------------------------------------------------*/
#ifndef cpmModelSelector_H
#define cpmModelSelector_H

#include "dictionary.H"
#include "error.H"

namespace Foam
{

template<class Model>
typename Model::dictionaryConstructorPtr selectModelConstructor
(
    const dictionary& couplingDict,
    const word& key,
    const word& defaultName
)
{
    const word name(couplingDict.lookupOrDefault<word>(key, defaultName));
    Info<< "Selecting " << key << " " << name << endl;
    auto cstrIter = Model::dictionaryConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            couplingDict, key, name, *Model::dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    return cstrIter();
}

} // End namespace Foam

#endif
