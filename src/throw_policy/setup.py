import os

from setuptools import find_packages, setup

package_name = 'throw_policy'

# The trained models (models/ at the workspace root) are this package's share data:
# share/throw_policy/models/<name>/{model.zip,card.json,progress.csv,landing.pt}.
# Sources relative to here.
_here = os.path.dirname(os.path.abspath(__file__))
_models_root = os.path.join(_here, '..', '..', 'models')
_models = []
for _name in sorted(os.listdir(_models_root)):
    _files = sorted(
        os.path.relpath(os.path.join(_models_root, _name, f), _here)
        for f in os.listdir(os.path.join(_models_root, _name))
        if f in ('model.zip', 'card.json', 'progress.csv', 'landing.pt')
    )
    if _files:
        _models.append(('share/' + package_name + '/models/' + _name, _files))

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test', 'test.*']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ]
    + _models,
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='throw-basket maintainers',
    maintainer_email='maintainer@throw-basket.dev',
    description='Learning to throw: SAC, DDPG, BC and residual physics on the throw_sim env.',
    license='Apache-2.0',
    # colcon runs pytest (not unittest) only if pytest is declared here.
    extras_require={'test': ['pytest']},
    entry_points={
        'console_scripts': [
            'throw_train = throw_policy.train:main',
            'throw_evaluate = throw_policy.evaluate:main',
            'policy_node = throw_policy.policy_node:main',
        ],
    },
)
