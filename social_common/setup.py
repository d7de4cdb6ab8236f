# catkin_python_setup() reads this: the social_common Python package lives in src/ (version from package.xml).
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(
    packages=["social_common"],
    package_dir={"": "src"},
))
