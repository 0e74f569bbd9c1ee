// Lets a module library build while its folder holds headers only.
