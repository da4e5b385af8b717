# cmake -DFOLDER=<dir> -DKEEP=<Type_,...> -P prune_included.cmake: removes the files fastddsgen
# wrote in FOLDER for types other than KEEP (its copies of the types the package's IDL includes;
# their own package's run makes them where their #include names them).
cmake_minimum_required(VERSION 3.25)
string(REPLACE "," ";" KEEP "${KEEP}")
file(GLOB files LIST_DIRECTORIES false "${FOLDER}/*")
foreach(file ${files})
  get_filename_component(name ${file} NAME)
  string(REGEX REPLACE "(PubSubTypes)?\\.(h|cxx|hpp|cpp)$" "" type "${name}")
  if(NOT type IN_LIST KEEP)
    file(REMOVE ${file})
  endif()
endforeach()
