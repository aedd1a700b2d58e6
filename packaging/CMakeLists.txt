# Packaging (CPack DEB) arrives with the hardware/installer issue.
