<?xml version="1.0"?>
<opencv_storage>
<cascade>
<?xml version = 