<?xml version="1.0"?>
<opencv_storage>
<haarcascade type_id="opencv-haar-classifier"><size>24 24</size></haarcascade>
</opencv_storage>
