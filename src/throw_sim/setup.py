from setuptools import find_packages, setup

package_name = 'throw_sim'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test', 'test.*']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        # the robot description PyBullet loads and sim_node publishes (/robot_description)
        ('share/' + package_name + '/urdf', ['urdf/ur5e_2f140.urdf']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='throw-basket maintainers',
    maintainer_email='maintainer@throw-basket.dev',
    description='PyBullet simulation of a UR5e arm throwing objects into a moving basket.',
    license='Apache-2.0',
    # colcon runs pytest (not unittest) only if pytest is declared here.
    extras_require={'test': ['pytest']},
    entry_points={
        'console_scripts': [
            'throw_bench = throw_sim.bench:main',
            'throw_demo = throw_sim.demo:main',
            'sim_node = throw_sim.sim_node:main',
            'gripper_controller = throw_sim.gripper_controller:main',
        ],
    },
)
