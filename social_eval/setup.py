# catkin_python_setup() reads this: the social_eval Python package lives in src/.
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(
    name="social_eval",
    version="0.1.0",
    packages=["social_eval", "social_eval.core", "social_eval.ros"],
    package_dir={"": "src"},
))
